! Manual Example 2 (Rosen-Suzuki, analytic gradients, NFDG = 1) written as new Fortran code with
! the conmin_bindings module: no COMMON block, a solver handle, the report on unit 6 at IPRINT = 5.
! It prints one CALL record per request (legacy_trace.f) so that the test compares the requests
! and the report with reference/conmin-legacy/manual_ex2_rosen_suzuki_analytic.
program bindings_rosen_suzuki
  use conmin_bindings
  implicit none
  type(c_ptr) :: s
  real(c_double) :: x(4), g(3), df(4), dg(4, 3), packed(4, 3), obj
  integer(c_int) :: request, wanted(3), nwanted, k, ncall, ierr
  s = conmin_create(4, 3)
  x = 1.0d0
  ierr = conmin_set_start(s, x)
  ierr = ierr + conmin_set_option(s, 'NFDG', 1d0)
  ierr = ierr + conmin_set_option(s, 'ITMAX', 40d0)
  ierr = ierr + conmin_set_option(s, 'IPRINT', 5d0)
  ! The legacy driver's dimensions N1..N5, printed in the IPRINT >= 2 heading (conmin_option:
  ! the name of earlier versions, kept).
  ierr = ierr + conmin_option(s, 'N1', 6d0) + conmin_option(s, 'N2', 11d0) + &
         conmin_option(s, 'N3', 11d0) + conmin_option(s, 'N4', 11d0) + conmin_option(s, 'N5', 22d0)
  ierr = ierr + conmin_report_to_unit6(s)
  if (ierr /= 0) error stop 'set-up failed'
  ncall = 0
  do
    request = conmin_next(s)
    if (request == CONMIN_ERROR) then
      write (0, '(A)') conmin_error_message(s)
      error stop 2
    end if
    if (request == CONMIN_FINISHED) exit
    call conmin_x(s, x)
    if (request == CONMIN_EVALUATE) then
      call rsfun(x, obj, g)
      ierr = conmin_set_values(s, obj, g)
    else
      call rsgrad(x, df, dg)
      nwanted = conmin_wanted_count(s)
      call conmin_wanted(s, wanted)
      do k = 1, nwanted
        packed(:, k) = dg(:, wanted(k) + 1)  ! 0-based constraint numbers
      end do
      ierr = conmin_set_gradient(s, df, packed)
      obj = conmin_obj(s)
      call conmin_g(s, g)
    end if
    if (ierr /= 0) error stop 'answer refused'
    ncall = ncall + 1
    call trace(ncall, request, x, 4, obj, g, 3, conmin_finite_difference_point(s), &
               conmin_iterations(s))
  end do
  call conmin_destroy(s)
end program bindings_rosen_suzuki

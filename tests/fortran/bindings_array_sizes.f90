! The conmin_bindings module with the caller's arrays longer and shorter than NDV and NCON, as a
! legacy program dimensions them (X(9) for NDV = 2): a small constrained quadratic,
!   minimize (x1 - 1)**2 + (x2 - 2)**2  subject to  x1 + x2 - 2 <= 0,
! whose optimum is x = (0.5, 1.5). Longer arrays get NDV (NCON) values and keep the rest; a
! shorter one is an error (ierr = CONMIN_ERROR), or, without ierr, the program stops with a
! message naming the array and NDV (run with the argument "short"). Also the names shared with
! the C interface: conmin_set_option, conmin_get_option, conmin_reason_text, conmin_version.
program bindings_array_sizes
  use conmin_bindings
  use, intrinsic :: ieee_arithmetic, only: ieee_is_nan
  implicit none
  real(c_double), parameter :: untouched = 777d0
  type(c_ptr) :: s
  real(c_double) :: x(9), g(5), x_short(1), g_none(0), x0(2)
  real(c_double), allocatable :: x_huge(:)
  integer(c_int) :: request, ierr, failures
  character(len=16) :: mode
  failures = 0
  call get_command_argument(1, mode)
  s = conmin_create(2, 1)
  x0 = [0d0, 0d0]
  ierr = conmin_set_start(s, x0) + conmin_set_option(s, 'ITMAX', 40d0)
  if (ierr /= CONMIN_OK) error stop 'set-up failed'
  if (trim(mode) == 'short') then
    call conmin_x(s, x_short)  ! no ierr: stops with the message
    error stop 'conmin_x with a short array did not stop'
  end if
  call check(conmin_set_option(s, 'IPRINT', 9d0) == CONMIN_ERROR, 'IPRINT = 9 refused when set')
  call check(index(conmin_error_message(s), 'conmin_set_option: IPRINT must be in 0..5, got 9') == 1, &
             'the message names IPRINT: '//conmin_error_message(s))
  call check(conmin_get_option(s, 'itmax') == 40d0, 'conmin_get_option reads ITMAX')
  call check(ieee_is_nan(conmin_get_option(s, 'NOPE')), 'an unknown option reads NaN')
  call check(index(conmin_error_message(s), 'unknown CONMIN option "NOPE"') > 0, 'and sets the error')
  x = untouched
  g = untouched
  do
    request = conmin_next(s)
    if (request == CONMIN_ERROR) then
      write (0, '(A)') conmin_error_message(s)
      error stop 2
    end if
    if (request == CONMIN_FINISHED) exit
    call conmin_x(s, x, ierr)
    call check(ierr == CONMIN_OK, 'x(9) for NDV = 2 is long enough')
    g(1) = x(1) + x(2) - 2d0
    ierr = conmin_set_values(s, (x(1) - 1d0)**2 + (x(2) - 2d0)**2, g)
  end do
  call conmin_x(s, x)
  call conmin_g(s, g)
  call check(all(x(3:) == untouched), 'x(3:9) left as they were')
  call check(all(g(2:) == untouched), 'g(2:5) left as they were')
  ! With the default DABFUN the run stops near the optimum, at (0.4850, 1.4814) when written.
  call check(abs(x(1) - 0.5d0) < 5d-2 .and. abs(x(2) - 1.5d0) < 5d-2, 'near the optimum (0.5, 1.5)')
  allocate (x_huge(2000000))
  x_huge = untouched
  call conmin_x(s, x_huge)
  call check(x_huge(1) == x(1) .and. x_huge(2000000) == untouched, 'x(2000000) reads NDV values')
  x_short = untouched
  call conmin_x(s, x_short, ierr)
  call check(ierr == CONMIN_ERROR .and. x_short(1) == untouched, 'x(1) for NDV = 2 is refused')
  call conmin_g(s, g_none, ierr)
  call check(ierr == CONMIN_ERROR, 'g(0) for NCON = 1 is refused')
  call check(len(conmin_reason_text(s)) > 0, 'conmin_reason_text: '//conmin_reason_text(s))
  call check(index(conmin_version(), '.') > 1, 'conmin_version: '//conmin_version())
  call conmin_destroy(s)
  if (failures > 0) error stop 1
  write (*, '(A)') 'all array-size checks passed'
contains
  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (ok) return
    write (0, '(A)') 'FAILED: '//what
    failures = failures + 1
  end subroutine check
end program bindings_array_sizes

! Module conmin_bindings: the C interface of the CONMIN port (conmin/conmin_c.h) for new Fortran
! code, through ISO_C_BINDING, with the names of the C functions. Legacy programs keep
! CALL CONMIN(...) with COMMON /CNMN1/; new code holds a solver handle and runs the
! reverse-communication loop without any COMMON block:
!
!   use conmin_bindings
!   type(c_ptr) :: s
!   s = conmin_create(4, 3)
!   ierr = conmin_set_start(s, x0)
!   ierr = conmin_set_option(s, 'ITMAX', 40d0)
!   do
!     request = conmin_next(s)
!     if (request <= 0) exit
!     call conmin_x(s, x)                    ! x(1:NDV); x may be longer
!     if (request == CONMIN_EVALUATE) then ... ierr = conmin_set_values(s, f, g)
!     else ... ierr = conmin_set_gradient(s, df, dg)
!   end do
!   print *, conmin_reason_text(s)
!   call conmin_destroy(s)
!
! Constraint numbers from conmin_wanted are 0-based, as in the C interface. The module is
! standard Fortran 2003 and needs only the C library (libconmin): its source is installed
! (<includedir>/conmin/fortran/conmin_bindings.f90) for compilers other than the one that built
! the installed .mod (conmin/README.md gives the command). The names of earlier versions
! (conmin_option, conmin_current_x, conmin_current_g, conmin_wanted_list) are kept as aliases.
! C's conmin_error() is conmin_error_message here: Fortran names ignore case, and CONMIN_ERROR is
! the status.
module conmin_bindings
  use, intrinsic :: iso_c_binding, only: c_ptr, c_int, c_double, c_char, c_null_char, &
                                          c_f_pointer, c_associated, c_funptr, &
                                          c_funloc, c_null_ptr, c_size_t
  use, intrinsic :: iso_fortran_env, only: output_unit, error_unit
  implicit none
  private
  public :: c_ptr, c_double, c_int
  public :: conmin_create, conmin_destroy, conmin_set_start, conmin_set_bounds, &
            conmin_set_linear, conmin_set_scaling, conmin_next, conmin_set_values, &
            conmin_set_gradient, conmin_obj, conmin_iterations, conmin_objective_calls, &
            conmin_gradient_calls, conmin_reason, conmin_finite_difference_point, &
            conmin_wanted_count, conmin_minimize
  public :: conmin_set_option, conmin_get_option, conmin_x, conmin_g, conmin_wanted, &
            conmin_error_message, conmin_reason_text, conmin_version, conmin_ndv, conmin_ncon, &
            conmin_report_to_unit6
  ! The names of earlier versions.
  public :: conmin_option, conmin_current_x, conmin_current_g, conmin_wanted_list

  ! conmin_status
  integer(c_int), parameter, public :: CONMIN_ERROR = -1, CONMIN_OK = 0, CONMIN_FINISHED = 0, &
                                       CONMIN_EVALUATE = 1, CONMIN_GRADIENT = 2
  ! conmin_termination (conmin_reason)
  integer(c_int), parameter, public :: CONMIN_RUNNING = 0, CONMIN_ITERATION_LIMIT = 1, &
    CONMIN_RELATIVE_CHANGE = 2, CONMIN_ABSOLUTE_CHANGE = 3, CONMIN_INFEASIBLE_LIMIT = 4, &
    CONMIN_ACTIVE_SET_OVERFLOW = 5, CONMIN_UNBOUNDED_OBJECTIVE = 6, &
    CONMIN_LINEAR_UNCONSTRAINED = 7, CONMIN_ANALYSIS_FAILED = 8, CONMIN_ABORTED = 9

  ! The names of earlier versions, as generic names of the new procedures.
  interface conmin_option
    module procedure conmin_set_option
  end interface conmin_option
  interface conmin_current_x
    module procedure conmin_x
  end interface conmin_current_x
  interface conmin_current_g
    module procedure conmin_g
  end interface conmin_current_g
  interface conmin_wanted_list
    module procedure conmin_wanted
  end interface conmin_wanted_list

  interface
    type(c_ptr) function conmin_create(ndv, ncon) bind(c, name='conmin_create')
      import :: c_ptr, c_int
      integer(c_int), value :: ndv, ncon
    end function conmin_create
    subroutine conmin_destroy(s) bind(c, name='conmin_destroy')
      import :: c_ptr
      type(c_ptr), value :: s
    end subroutine conmin_destroy
    integer(c_int) function conmin_set_start(s, x0) bind(c, name='conmin_set_start')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: s
      real(c_double), intent(in) :: x0(*)
    end function conmin_set_start
    integer(c_int) function conmin_set_bounds(s, vlb, vub) bind(c, name='conmin_set_bounds')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: s
      real(c_double), intent(in) :: vlb(*), vub(*)
    end function conmin_set_bounds
    integer(c_int) function conmin_set_linear(s, isc) bind(c, name='conmin_set_linear')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
      integer(c_int), intent(in) :: isc(*)
    end function conmin_set_linear
    integer(c_int) function conmin_set_scaling(s, scal) bind(c, name='conmin_set_scaling')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: s
      real(c_double), intent(in) :: scal(*)
    end function conmin_set_scaling
    integer(c_int) function c_set_option(s, name, value) bind(c, name='conmin_set_option')
      import :: c_ptr, c_int, c_double, c_char
      type(c_ptr), value :: s
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), value :: value
    end function c_set_option
    real(c_double) function c_get_option(s, name) bind(c, name='conmin_get_option')
      import :: c_ptr, c_double, c_char
      type(c_ptr), value :: s
      character(kind=c_char), intent(in) :: name(*)
    end function c_get_option
    integer(c_int) function conmin_ndv(s) bind(c, name='conmin_ndv')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_ndv
    integer(c_int) function conmin_ncon(s) bind(c, name='conmin_ncon')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_ncon
    integer(c_int) function conmin_next(s) bind(c, name='conmin_next')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_next
    type(c_ptr) function c_x(s) bind(c, name='conmin_x')
      import :: c_ptr
      type(c_ptr), value :: s
    end function c_x
    type(c_ptr) function c_g(s) bind(c, name='conmin_g')
      import :: c_ptr
      type(c_ptr), value :: s
    end function c_g
    integer(c_int) function conmin_finite_difference_point(s) &
        bind(c, name='conmin_finite_difference_point')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_finite_difference_point
    integer(c_int) function conmin_wanted_count(s) bind(c, name='conmin_wanted_count')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_wanted_count
    type(c_ptr) function c_wanted(s) bind(c, name='conmin_wanted')
      import :: c_ptr
      type(c_ptr), value :: s
    end function c_wanted
    integer(c_int) function conmin_set_values(s, obj, g) bind(c, name='conmin_set_values')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: s
      real(c_double), value :: obj
      real(c_double), intent(in) :: g(*)
    end function conmin_set_values
    integer(c_int) function conmin_set_gradient(s, df, dg) bind(c, name='conmin_set_gradient')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: s
      real(c_double), intent(in) :: df(*), dg(*)
    end function conmin_set_gradient
    integer(c_int) function conmin_minimize(s, values, gradient, user) &
        bind(c, name='conmin_minimize')
      import :: c_ptr, c_int, c_funptr
      type(c_ptr), value :: s
      type(c_funptr), value :: values, gradient
      type(c_ptr), value :: user
    end function conmin_minimize
    real(c_double) function conmin_obj(s) bind(c, name='conmin_obj')
      import :: c_ptr, c_double
      type(c_ptr), value :: s
    end function conmin_obj
    integer(c_int) function conmin_iterations(s) bind(c, name='conmin_iterations')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_iterations
    integer(c_int) function conmin_objective_calls(s) bind(c, name='conmin_objective_calls')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_objective_calls
    integer(c_int) function conmin_gradient_calls(s) bind(c, name='conmin_gradient_calls')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_gradient_calls
    integer(c_int) function conmin_reason(s) bind(c, name='conmin_reason')
      import :: c_ptr, c_int
      type(c_ptr), value :: s
    end function conmin_reason
    type(c_ptr) function c_error(s) bind(c, name='conmin_error')
      import :: c_ptr
      type(c_ptr), value :: s
    end function c_error
    type(c_ptr) function c_reason_text(s) bind(c, name='conmin_reason_text')
      import :: c_ptr
      type(c_ptr), value :: s
    end function c_reason_text
    type(c_ptr) function c_version() bind(c, name='conmin_version')
      import :: c_ptr
    end function c_version
    integer(c_size_t) function c_strlen(text) bind(c, name='strlen')
      import :: c_ptr, c_size_t
      type(c_ptr), value :: text
    end function c_strlen
    integer(c_int) function c_set_report(s, report, user) bind(c, name='conmin_set_report')
      import :: c_ptr, c_int, c_funptr
      type(c_ptr), value :: s
      type(c_funptr), value :: report
      type(c_ptr), value :: user
    end function c_set_report
  end interface

contains

  !> The printed report (IPRINT 1..5) goes to unit 6, between the program's own records.
  integer(c_int) function conmin_report_to_unit6(s)
    type(c_ptr), intent(in) :: s
    conmin_report_to_unit6 = c_set_report(s, c_funloc(report_line), c_null_ptr)
  end function conmin_report_to_unit6

  !> One record of the report, written with (A) so that trailing blanks are kept as the legacy
  !> FORMAT statements write them.
  subroutine report_line(line, user) bind(c, name='conmin_fortran_report_line')
    type(c_ptr), value :: line
    type(c_ptr), value :: user
    if (c_associated(user)) continue
    write (output_unit, '(A)') c_string(line)
  end subroutine report_line

  !> A NUL-terminated C string as a Fortran string ('' for NULL).
  function c_string(text) result(out)
    type(c_ptr), intent(in) :: text
    character(len=:), allocatable :: out
    character(kind=c_char), pointer :: p(:)
    integer :: n, i
    if (.not. c_associated(text)) then
      out = ''
      return
    end if
    n = int(c_strlen(text))
    call c_f_pointer(text, p, [n])
    allocate (character(len=n) :: out)
    do i = 1, n
      out(i:i) = p(i)
    end do
  end function c_string

  !> conmin_set_option with a Fortran string (the legacy name: 'ITMAX', 'DELFUN', ...).
  integer(c_int) function conmin_set_option(s, name, value)
    type(c_ptr), intent(in) :: s
    character(len=*), intent(in) :: name
    real(c_double), intent(in) :: value
    conmin_set_option = c_set_option(s, trim(name)//c_null_char, value)
  end function conmin_set_option

  !> The value of an option (NaN, and conmin_error set, for an unknown name).
  real(c_double) function conmin_get_option(s, name)
    type(c_ptr), intent(in) :: s
    character(len=*), intent(in) :: name
    conmin_get_option = c_get_option(s, trim(name)//c_null_char)
  end function conmin_get_option

  !> The point of the current request (or the final design) in x(1:NDV); x may be longer (the
  !> rest is left as it is). A shorter x is an error: ierr = CONMIN_ERROR when given, else the
  !> program stops with the message.
  subroutine conmin_x(s, x, ierr)
    type(c_ptr), intent(in) :: s
    real(c_double), intent(inout) :: x(:)
    integer(c_int), intent(out), optional :: ierr
    call copy_out(c_x(s), int(conmin_ndv(s)), 'conmin_x: x', 'NDV', x, ierr)
  end subroutine conmin_x

  !> The constraint values held by the solver in g(1:NCON); as conmin_x for a longer or shorter g.
  subroutine conmin_g(s, g, ierr)
    type(c_ptr), intent(in) :: s
    real(c_double), intent(inout) :: g(:)
    integer(c_int), intent(out), optional :: ierr
    call copy_out(c_g(s), int(conmin_ncon(s)), 'conmin_g: g', 'NCON', g, ierr)
  end subroutine conmin_g

  !> Copies n values from the C array `from` into to(1:n), or reports that `to` is shorter.
  subroutine copy_out(from, n, what, size_name, to, ierr)
    type(c_ptr), intent(in) :: from
    integer, intent(in) :: n
    character(len=*), intent(in) :: what, size_name
    real(c_double), intent(inout) :: to(:)
    integer(c_int), intent(out), optional :: ierr
    real(c_double), pointer :: p(:)
    character(len=24) :: have, need
    if (present(ierr)) ierr = CONMIN_OK
    if (size(to) < n) then
      write (have, '(I0)') size(to)
      write (need, '(I0)') n
      if (present(ierr)) then
        ierr = CONMIN_ERROR
        return
      end if
      write (error_unit, '(A)') what//' has '//trim(have)//' elements, fewer than '// &
                                size_name//' = '//trim(need)
      stop 2
    end if
    if (n == 0 .or. .not. c_associated(from)) return
    call c_f_pointer(from, p, [n])
    to(1:n) = p
  end subroutine copy_out

  !> NFDG = 1 gradient request: the wanted constraints, 0-based, in wanted(1:conmin_wanted_count).
  subroutine conmin_wanted(s, wanted)
    type(c_ptr), intent(in) :: s
    integer(c_int), intent(out) :: wanted(:)
    integer(c_int), pointer :: p(:)
    integer :: n
    n = min(size(wanted), int(conmin_wanted_count(s)))
    if (n == 0) return
    call c_f_pointer(c_wanted(s), p, [n])
    wanted(1:n) = p
  end subroutine conmin_wanted

  !> The last error message of the solver ('' if none): C's conmin_error(), under another name
  !> because Fortran names ignore case and CONMIN_ERROR is the status.
  function conmin_error_message(s) result(text)
    type(c_ptr), intent(in) :: s
    character(len=:), allocatable :: text
    text = c_string(c_error(s))
  end function conmin_error_message

  !> Why the run stopped, in words.
  function conmin_reason_text(s) result(text)
    type(c_ptr), intent(in) :: s
    character(len=:), allocatable :: text
    text = c_string(c_reason_text(s))
  end function conmin_reason_text

  !> The library version, "MAJOR.MINOR.PATCH".
  function conmin_version() result(text)
    character(len=:), allocatable :: text
    text = c_string(c_version())
  end function conmin_version

end module conmin_bindings

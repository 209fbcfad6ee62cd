// A minimal C++20 coroutine type for the legacy re-entrant routines: CONMIN, CNMN01, CNMN03 and
// CNMN06 "return to the caller for a function value and resume at a label" (IGOTO/JGOTO). Here
// each such routine is a coroutine that co_yields the Request and is resumed when it is answered;
// its locals live in the coroutine frame owned by the solver object (no globals).
#pragma once

#include <conmin/solver.hpp>
#include <coroutine>
#include <exception>
#include <utility>

namespace conmin::detail {

class Routine {
 public:
  struct promise_type {
    Request pending = Request::finished;
    std::exception_ptr error;
    Routine get_return_object() { return Routine{Handle::from_promise(*this)}; }
    std::suspend_always initial_suspend() noexcept { return {}; }
    std::suspend_always final_suspend() noexcept { return {}; }
    std::suspend_always yield_value(Request r) noexcept {
      pending = r;
      return {};
    }
    void return_void() noexcept {}
    void unhandled_exception() { error = std::current_exception(); }
  };
  using Handle = std::coroutine_handle<promise_type>;

  Routine() = default;
  explicit Routine(Handle h) : handle_(h) {}
  Routine(Routine&& other) noexcept : handle_(std::exchange(other.handle_, {})) {}
  Routine& operator=(Routine&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, {});
    }
    return *this;
  }
  Routine(const Routine&) = delete;
  Routine& operator=(const Routine&) = delete;
  ~Routine() { reset(); }

  /// Runs to the next request; true when suspended at one, false when the routine returned.
  bool resume() {
    handle_.resume();
    if (handle_.promise().error) std::rethrow_exception(handle_.promise().error);
    return !handle_.done();
  }
  Request request() const { return handle_.promise().pending; }
  bool valid() const { return static_cast<bool>(handle_); }
  void reset() {
    if (handle_) handle_.destroy();
    handle_ = {};
  }

 private:
  Handle handle_{};
};

}  // namespace conmin::detail

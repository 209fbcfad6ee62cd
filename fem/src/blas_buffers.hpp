// OpenBLAS's work buffers, reserved before the first LAPACK call (internal header).
//
// Why: OpenBLAS (Debian's libopenblas0-pthread 0.3.21) takes a 128 MiB work buffer from a global
// table for every BLAS call the banded Cholesky makes (dtrsm, dsyrk, dgemm inside dpbtrf; dtbsv
// inside dpbtrs) and maps a new one (mmap) whenever all mapped buffers are busy. When that mmap
// fails (an address-space limit, `ulimit -v`, or no memory left) it retries forever at 100 % CPU
// (driver/others/memory.c, blas_memory_alloc: `do { ... } while (map_address == -1)`): the run
// hangs instead of reporting. So fem reserves the buffers itself, once, before the first call:
// each after a probe mmap of the same size that shows it can be mapped (a failed probe throws
// std::bad_alloc, exit 5 "out of memory", before OpenBLAS is asked), and then lets at most as many
// calls run at once as buffers were reserved, so that OpenBLAS never has to map another one.
#pragma once

namespace fem {

// A permit for one LAPACK call (dpbtrf or dpbtrs), held for its lifetime. The first permit ever
// asked for reserves the buffers: up to one per hardware thread (fewer when the address space does
// not hold more; the calls then wait for each other, with the same results); std::bad_alloc when
// not even one fits. Without OpenBLAS (another LAPACK: its symbols absent) a permit costs nothing.
class BlasCallPermit {
 public:
  BlasCallPermit();
  ~BlasCallPermit();
  BlasCallPermit(const BlasCallPermit&) = delete;
  BlasCallPermit& operator=(const BlasCallPermit&) = delete;
};

}  // namespace fem

// OpenBLAS's work buffers reserved before the first LAPACK call (blas_buffers.hpp).
#include "blas_buffers.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <new>
#include <semaphore>
#include <thread>
#include <vector>

extern "C" {
// OpenBLAS's buffer table (driver/others/memory.c); weak, so that fem also links against another
// LAPACK (the symbols absent: null, and nothing is reserved).
void* blas_memory_alloc(int procpos) __attribute__((weak));
void blas_memory_free(void* buffer) __attribute__((weak));
// OpenBLAS's thread-count control (weak for the same reason).
void openblas_set_num_threads(int num_threads) __attribute__((weak));
}

namespace fem {
namespace {

// The size OpenBLAS maps per buffer: BUFFER_SIZE plus its header, one mmap of exactly 134217728
// bytes in `strace -e mmap` of a dpbtrf call (Debian's 0.3.21, x86_64).
constexpr std::size_t kBufferBytes = std::size_t{128} << 20;
// More than any pool here runs at once, and well below OpenBLAS's table (NUM_BUFFERS >= 50).
constexpr int kMaxBuffers = 32;

std::counting_semaphore<kMaxBuffers> permits(0);

// True when kBufferBytes can be mapped now: mapped and unmapped again at once, untouched.
bool buffer_fits() {
  void* probe = ::mmap(nullptr, kBufferBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (probe == MAP_FAILED) return false;
  ::munmap(probe, kBufferBytes);
  return true;
}

// Maps up to `wanted` buffers in OpenBLAS's table, holding each until all are mapped so that
// every one is a new entry, then returns them (mapped and free, for the calls to reuse). Before
// this no BLAS call of fem has run, so no mapped entry is free and each blas_memory_alloc maps
// one, right after the probe that showed it fits. Returns how many are reserved.
int reserve_buffers(int wanted) {
  std::vector<void*> held;
  while (static_cast<int>(held.size()) < wanted && buffer_fits()) {
    void* buffer = blas_memory_alloc(0);
    if (buffer == nullptr) break;  // OpenBLAS's table is full
    held.push_back(buffer);
  }
  for (void* buffer : held) blas_memory_free(buffer);
  return static_cast<int>(held.size());
}

void reserve_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    // One thread per call (banded_cholesky.cpp says why); before the reservation, which then
    // counts the calling threads only.
    if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
    if (blas_memory_alloc == nullptr || blas_memory_free == nullptr) {
      permits.release(kMaxBuffers);  // another LAPACK: no table to keep bounded
      return;
    }
    const int wanted = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kMaxBuffers);
    const int reserved = reserve_buffers(wanted);
    if (reserved == 0) throw std::bad_alloc();  // call_once runs it again at the next permit
    permits.release(reserved);
  });
}

}  // namespace

BlasCallPermit::BlasCallPermit() {
  reserve_once();
  permits.acquire();
}

BlasCallPermit::~BlasCallPermit() { permits.release(); }

}  // namespace fem

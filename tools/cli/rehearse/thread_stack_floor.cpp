// Debian's CivetWeb starts its threads with 100 KiB stacks, and glibc carves each thread's static
// TLS out of the stack it is given — OpenBLAS alone takes 60 KiB of it in this program — so the
// live view's workers overflowed their stacks on the first request. This program's definition
// of pthread_attr_setstacksize comes first for every library and raises a request below 1 MiB to
// 1 MiB before handing it to glibc's.
#include <dlfcn.h>
#include <pthread.h>

#include <algorithm>
#include <cstddef>

extern "C" int pthread_attr_setstacksize(pthread_attr_t* attributes, std::size_t size) {
  using Setter = int (*)(pthread_attr_t*, std::size_t);
  static const auto glibc = reinterpret_cast<Setter>(dlsym(RTLD_NEXT, "pthread_attr_setstacksize"));
  constexpr std::size_t kFloor = std::size_t{1} << 20;
  return glibc(attributes, std::max(size, kFloor));
}

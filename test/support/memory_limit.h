#pragma once
// Fuzz targets: a mutant that makes a reader allocate without bound ends with bad_alloc (which the
// reader must turn into a ConfigError) instead of taking the machine's memory or minutes of paging.
// Under AddressSanitizer, which reserves a vast address space, scripts/sanitize.sh sets
// hard_rss_limit_mb instead.
#include <sys/resource.h>

namespace ibis::test {

inline void limitAddressSpace() {
#if !defined(__SANITIZE_ADDRESS__)
  const rlim_t limit = rlim_t{4} << 30;
  rlimit r{};
  if (::getrlimit(RLIMIT_AS, &r) == 0 && (r.rlim_cur == RLIM_INFINITY || r.rlim_cur > limit)) {
    r.rlim_cur = limit;
    ::setrlimit(RLIMIT_AS, &r);
  }
#endif
}

}  // namespace ibis::test

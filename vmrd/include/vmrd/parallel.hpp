// Work over many files on several threads, with progress on the calling thread.
#pragma once

#include <cstddef>
#include <functional>

namespace vmrd {

// Calls body(k) for every k in [0, total), on `threads` threads (0: one per core; fewer when
// there is little work), taking small chunks in order so the threads stay busy. The calling
// thread works too and is the only one to call progress(done, total): now and then, and once at
// the end. `body` must not throw: catch inside it and keep what is needed (the callers keep the
// first failure in index order).
void parallel_for(std::size_t total, unsigned threads, const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace vmrd

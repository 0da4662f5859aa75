// A planted heap-use-after-free: the proof that the sanitizer build catches one. It is not part
// of the normal suite; tests/sanitizers/CMakeLists.txt builds and registers it only when the
// tree is configured with -DRCVSIM_PLANT_USE_AFTER_FREE=ON (see tests/sanitizers/README).
//
// Built with RCVSIM_SANITIZE=ON it must end with ASan's "heap-use-after-free" report and a
// non-zero status; built without sanitizers the read is undefined behaviour that usually goes
// unnoticed (the program then says so and fails too), which is why CI gates on the sanitizer run.
#include <cstdio>
#include <memory>
#include <vector>

namespace {

// the shape of a real mistake: a reference into a vector kept across a push_back that grows it
int firstAfterGrowth(std::vector<int>& values) {
  const int& first = values.front();
  values.push_back(42);  // reallocates: `first` now points into freed memory
  return first;          // heap-use-after-free (a READ of 4 bytes)
}

}  // namespace

int main() {
  std::vector<int> values{1};
  values.shrink_to_fit();  // capacity 1, so the push_back must reallocate
  const int read = firstAfterGrowth(values);
  // reached only when nothing caught the read: fail as well, saying why
  std::printf("planted use-after-free read %d and nothing reported it: not a sanitizer build\n",
              read);
  return 1;
}

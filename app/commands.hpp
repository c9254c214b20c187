#pragma once
#include <string>
#include <vector>

namespace app {
struct RunArgs {
  std::string file, out;
  bool rate_check = false;
  int threads = 0;
};
struct BenchArgs {
  long steps = 20000;
  long warmup = 200;
  std::vector<int> threads;
};
int cmd_run(const RunArgs& a);
int cmd_bench(const BenchArgs& a);
}  // namespace app

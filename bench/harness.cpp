#include "bench/harness.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <utility>

namespace ink::bench {

namespace {
std::vector<std::pair<std::string, Kernel>>& registry() {
  static std::vector<std::pair<std::string, Kernel>> kernels;
  return kernels;
}
}  // namespace

Register::Register(const char* name, Kernel kernel) { registry().emplace_back(name, std::move(kernel)); }

double nowMicros() {
  using namespace std::chrono;
  return duration<double, std::micro>(steady_clock::now().time_since_epoch()).count();
}

std::vector<double> timeRuns(const std::function<void()>& fn, double minMillis, int minRuns) {
  std::vector<double> runs;
  double start = nowMicros();
  while (int(runs.size()) < minRuns || nowMicros() - start < minMillis * 1000.0) {
    double t0 = nowMicros();
    fn();
    runs.push_back(nowMicros() - t0);
  }
  return runs;
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double maxOf(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

}  // namespace ink::bench

// Prints one JSON object per figure, one per line; optional argv[1] filters kernels by prefix,
// optional argv[2] runs each kernel that many times in turn (the later rounds show a kernel on
// code already compiled: node compiles each wasm function on its first call).
int main(int argc, char** argv) {
  using namespace ink::bench;
  std::string filter = argc > 1 ? argv[1] : "";
  int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 1;
  for (int round = 0; round < rounds; ++round) {
    for (auto& [name, kernel] : registry()) {
      if (!filter.empty() && name.rfind(filter, 0) != 0) continue;
      std::vector<Figure> figures;
      kernel(figures);
      for (auto& f : figures)
        std::printf("{\"kernel\":\"%s\",\"name\":\"%s\",\"value\":%.6g,\"unit\":\"%s\",\"note\":\"%s\"}\n",
                    name.c_str(), f.name.c_str(), f.value, f.unit.c_str(), f.note.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}

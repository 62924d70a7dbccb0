#pragma once
// A small timing harness compiled both natively and to wasm (run under node), so the same
// kernels give the wasm/native ratios in one run of scripts/bench.
#include <functional>
#include <string>
#include <vector>

namespace ink::bench {

struct Figure {
  std::string name;   // e.g. "fit.online.per_sample"
  double value;       // in `unit`
  std::string unit;   // "us", "ms", "bytes", "ratio", ...
  std::string note;   // what was measured, briefly
};

/// A kernel runs its measurement and reports figures.
using Kernel = std::function<void(std::vector<Figure>& out)>;

/// Registers a kernel at static-initialisation time: `static Register r("name", fn);`
struct Register {
  Register(const char* name, Kernel kernel);
};

/// Monotonic wall clock in microseconds.
double nowMicros();

/// Runs fn repeatedly for at least minMillis (and at least minRuns times) and returns the
/// per-run times in microseconds.
std::vector<double> timeRuns(const std::function<void()>& fn, double minMillis = 200,
                             int minRuns = 3);
double mean(const std::vector<double>& v);
double median(std::vector<double> v);
double maxOf(const std::vector<double>& v);

}  // namespace ink::bench

/// Times solveMunkres against scipy.optimize.linear_sum_assignment on seeded random matrices (uniform
/// integers 0..1e6). Prints one line per size:
///   munkres rows=<> cols=<> ours_ms=<> scipy_ms=<> ratio=<ours/scipy> totals_agree=<yes|no>
/// with scipy_ms=n/a if /usr/bin/python3 or scipy is missing. Never fails on time; exits 1 only if the
/// totals disagree.
///   munkres_bench [PATH_TO_scipy_lsa.py]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "mission_planner/linear_assignment.h"

namespace
{
using mission_planner::CostMatrix;
using mission_planner::solveMunkres;

constexpr const char* kPython = "/usr/bin/python3";

/// scipy_lsa.py: MUNKRES_BENCH_SCIPY_SCRIPT if the build defines it, else next to this source file.
std::string defaultScript()
{
#ifdef MUNKRES_BENCH_SCIPY_SCRIPT
  return MUNKRES_BENCH_SCIPY_SCRIPT;
#else
  return (std::filesystem::path(__FILE__).parent_path() / "scipy_lsa.py").string();
#endif
}

CostMatrix randomMatrix(std::size_t rows, std::size_t cols, std::mt19937_64& rng)
{
  std::uniform_int_distribution<int> value(0, 1000000);
  CostMatrix m(rows, cols);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c)
      m(r, c) = value(rng);
  return m;
}

double medianMillis(const CostMatrix& m, int repetitions, double* total)
{
  std::vector<double> samples;
  for (int k = 0; k < repetitions; ++k)
  {
    const auto start = std::chrono::steady_clock::now();
    const mission_planner::AssignmentSolution s = solveMunkres(m);
    const auto end = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    *total = s.total;
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

/// Writes m as raw little-endian float64, row-major, to a new temporary file; returns its path or "".
std::string writeRawMatrix(const CostMatrix& m)
{
  std::string path = (std::filesystem::temp_directory_path() /
                      ("munkres_bench_" + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) + "_XXXXXX"))
                       .string();
  const int fd = mkstemp(path.data());
  if (fd < 0)
    return "";
  close(fd);
  std::vector<unsigned char> bytes;
  bytes.reserve(m.values().size() * 8);
  for (double x : m.values())
  {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    for (int b = 0; b < 8; ++b)
      bytes.push_back(static_cast<unsigned char>(bits >> (8 * b)));
  }
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out)
  {
    std::remove(path.c_str());
    return "";
  }
  return path;
}

std::string shellQuote(const std::string& s)
{
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct ScipyResult
{
  bool ok = false;
  double total = 0.0;
  double ms = 0.0;
};

ScipyResult runScipy(const std::string& script, const CostMatrix& m, int repetitions)
{
  ScipyResult result;
  if (access(kPython, X_OK) != 0)
    return result;
  const std::string file = writeRawMatrix(m);
  if (file.empty())
    return result;
  const std::string command = shellQuote(kPython) + " " + shellQuote(script) + " " + shellQuote(file) + " " +
                              std::to_string(m.rows()) + " " + std::to_string(m.cols()) + " " +
                              std::to_string(repetitions);
  if (FILE* pipe = popen(command.c_str(), "r"))
  {
    char line[256] = {};
    const bool got_line = std::fgets(line, sizeof line, pipe) != nullptr;
    const int status = pclose(pipe);
    result.ok = got_line && status == 0 && std::sscanf(line, "total=%lf ms=%lf", &result.total, &result.ms) == 2;
  }
  std::remove(file.c_str());
  return result;
}

}  // namespace

int main(int argc, char** argv)
{
  const std::string script = argc > 1 ? argv[1] : defaultScript();
  struct Size
  {
    std::size_t rows;
    std::size_t cols;
    int repetitions;
  };
  const Size sizes[] = {{100, 100, 21}, {1000, 1000, 5}, {200, 1000, 7}, {1000, 200, 7}};
  std::mt19937_64 rng(20240601);
  bool all_agree = true;
  for (const Size& size : sizes)
  {
    const CostMatrix m = randomMatrix(size.rows, size.cols, rng);
    double ours_total = 0.0;
    const double ours_ms = medianMillis(m, size.repetitions, &ours_total);
    const ScipyResult scipy = runScipy(script, m, size.repetitions);
    std::printf("munkres rows=%zu cols=%zu ours_ms=%.3f", size.rows, size.cols, ours_ms);
    if (scipy.ok)
    {
      const bool agree = std::abs(ours_total - scipy.total) <= 1e-9 * std::max(1.0, std::abs(scipy.total));
      all_agree = all_agree && agree;
      std::printf(" scipy_ms=%.3f ratio=%.2f totals_agree=%s\n", scipy.ms, ours_ms / scipy.ms, agree ? "yes" : "no");
    }
    else
      std::printf(" scipy_ms=n/a ratio=n/a totals_agree=n/a\n");
    std::fflush(stdout);
  }
  return all_agree ? 0 : 1;
}

/// The generated-hall suite at scale: halls of maps/generate.py (seeds 1..300 unless given), each checked as
/// warehousim/hall_check.h says with every supervisor and 1, 2, half and all of its docks' vehicles. Prints
/// what fails, then `halls=N built=N delivered=N deadlocks=N collisions=N mean_time_over_lb_tight=X` (time over the
/// bound a schedule can approach, lower_bound.h) and a line per
/// supervisor. Never fails on time.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "generated_halls.h"

int main(int argc, char** argv)
{
  const int first = argc > 1 ? std::atoi(argv[1]) : 1;
  const int halls = argc > 2 ? std::atoi(argv[2]) : 300;
  warehousim::testing::ScratchDir scratch("hall_bench");
  warehousim::HallCheckOptions options;
  options.supervisors = warehousim::testing::hallSupervisors();
  int built = 0, delivered = 0, deadlocks = 0, collisions = 0, cramped = 0, not_well_formed = 0;
  struct Sum
  {
    int runs = 0, ok = 0;
    double over_lb = 0.0;
  };
  std::map<std::string, Sum> per_supervisor;
  Sum all;
  const auto start = std::chrono::steady_clock::now();
  for (int seed = first; seed < first + halls; ++seed)
  {
    const std::filesystem::path dir = scratch.path() / std::to_string(seed);
    warehousim::HallCheck check;
    try
    {
      warehousim::testing::generateHall(seed, dir);
      check = warehousim::checkHall((dir / "hall.mif").string(), (dir / "orders").string(), options);
    }
    catch (const std::exception& e)
    {
      check.problems.push_back(e.what());
    }
    built += check.built ? 1 : 0;
    delivered += check.delivered() ? 1 : 0;
    cramped += check.notes.empty() ? 0 : 1;
    not_well_formed += check.resources_well_formed == "well_formed=yes" ? 0 : 1;
    for (const warehousim::HallRun& run : check.runs)
    {
      deadlocks += run.metrics.deadlocks;
      collisions += run.metrics.collisions;
      for (Sum* sum : {&per_supervisor[run.supervisor], &all})
      {
        ++sum->runs;
        if (run.ok && run.metrics.lb_tight_s > 0.0)
        {
          ++sum->ok;
          sum->over_lb += run.metrics.time_s / run.metrics.lb_tight_s;
        }
      }
    }
    for (const std::string& problem : check.problems)
      std::printf("hall seed=%d: %s\n", seed, problem.c_str());
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("halls=%d built=%d delivered=%d deadlocks=%d collisions=%d mean_time_over_lb_tight=%.2f\n", halls, built,
              delivered, deadlocks, collisions, all.ok ? all.over_lb / all.ok : 0.0);
  for (const auto& [name, sum] : per_supervisor)
    std::printf("supervisor=%s runs=%d ok=%d mean_time_over_lb_tight=%.2f\n", name.c_str(), sum.runs, sum.ok,
                sum.ok ? sum.over_lb / sum.ok : 0.0);
  std::printf("halls_with_cramped_endpoints=%d resources_not_well_formed=%d wall_s=%.0f\n", cramped, not_well_formed,
              wall);
  return 0;
}

// batch_scaling [ROWS] [ROUNDS]: wall time per row of Engine::evaluate_batch on K_P with 1 thread
// and with all cores, alternating, on ROWS seeded random rows (default 2^20, 8 rounds); prints
// the median of each and their ratio. Large batches, where thread start-up is negligible.
// Then (Linux) it times one thread pinned to each core in turn: the cores of a virtual machine
// need not be equally fast, and the best the threads can do is the sum of the cores' rates.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

#include "fuzzy/fuzzy.hpp"

int main(int argc, char** argv) {
  const std::size_t rows = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : (1u << 20);
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 8;
  const fuzzy::Engine kp = fuzzy::load_engine(FUZZYTRACK_SOURCE_DIR "/rules/paper/kp.ini");
  std::mt19937_64 rng(20160512);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> in(2 * rows), out(rows);
  for (double& x : in) x = u(rng);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<double> one, all;
  for (int r = 0; r < rounds; ++r) {
    for (unsigned threads : {1u, cores}) {
      const auto t0 = std::chrono::steady_clock::now();
      kp.evaluate_batch(in, out, threads);
      const auto t1 = std::chrono::steady_clock::now();
      (threads == 1 ? one : all).push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(rows));
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("batch K_P, %zu rows: 1 thread %.1f ns/row, %u threads %.1f ns/row: %.2fx\n", rows, median(one),
              cores, median(all), median(one) / median(all));
#if defined(__linux__)
  // One thread pinned to each core: the ideal for all cores is the sum of their rates.
  double rate_sum = 0.0;
  for (unsigned c = 0; c < cores; ++c) {
    std::vector<double> pinned;
    std::thread t([&] {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(c, &set);
      if (pthread_setaffinity_np(pthread_self(), sizeof set, &set) != 0) return;
      fuzzy::Workspace ws = kp.make_workspace();
      for (int r = 0; r < rounds; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        kp.evaluate_batch(in, out, ws);
        const auto t1 = std::chrono::steady_clock::now();
        pinned.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(rows));
      }
    });
    t.join();
    if (pinned.empty()) {
      std::printf("core %u: could not pin a thread to it\n", c);
      return 0;
    }
    std::printf("1 thread pinned to core %u: %.1f ns/row\n", c, median(pinned));
    rate_sum += 1.0 / median(pinned);
  }
  std::printf("ideal for %u threads (the sum of the cores' rates): %.1f ns/row; measured %.1f: %.0f%% of it\n",
              cores, 1.0 / rate_sum, median(all), 100.0 / rate_sum / median(all));
#endif
}

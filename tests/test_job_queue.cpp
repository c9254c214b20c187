// The job queue (calibration/job_queue.hpp): a stop signal to the study stops its children too.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "calibration/job_queue.hpp"
#include "sim/types.hpp"

TEST_CASE("A study stopped by SIGTERM stops its running children and says how to resume", "[jobs]") {
  const std::string dir = std::filesystem::temp_directory_path() / ("stemcut_jobs_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  // Two children that would run 30 s; run_jobs returns only once it has reaped them.
  std::vector<calibration::Job> jobs = {{"a", dir + "/a", {"/bin/sleep", "30"}}, {"b", dir + "/b", {"/bin/sleep", "30"}}};
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    kill(getpid(), SIGTERM);
  });
  struct sigaction before {};
  sigaction(SIGTERM, nullptr, &before);
  const auto t0 = std::chrono::steady_clock::now();
  std::string message;
  try {
    calibration::run_jobs(jobs, 2, [](const calibration::Job&) { return false; }, nullptr);
  } catch (const sim::UserError& e) {
    message = e.what();
  }
  stopper.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(message.find("stopped by signal 15 with 2 run(s) going") != std::string::npos);
  CHECK(seconds < 10);  // the children were stopped, not waited out (30 s)
  // after the queue, the handler of before it is back (Catch2's, here)
  struct sigaction after {};
  sigaction(SIGTERM, nullptr, &after);
  CHECK(after.sa_handler == before.sa_handler);
  std::filesystem::remove_all(dir);
}

#include "calibration/job_queue.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "sim/types.hpp"

extern char** environ;

namespace calibration {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
void on_stop(int sig) { g_stop_signal = sig; }

// SIGINT and SIGTERM caught while the queue runs (and the previous handlers back after it), so
// that a stopped study stops its children too instead of leaving them to run on unseen.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

pid_t spawn(const Job& j) {
  std::filesystem::create_directories(j.dir);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = j.dir + "/job.log";
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const auto& a : j.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {  // say why in the job's log
    std::ofstream(log) << "could not start " << j.argv[0] << ": " << std::strerror(rc) << "\n";
    return -1;
  }
  return pid;
}

}  // namespace

std::vector<JobOutcome> run_jobs(const std::vector<Job>& jobs, int parallel, const std::function<bool(const Job&)>& done,
                                 const std::function<void(const JobOutcome&, int, int)>& on_finish) {
  if (parallel < 1) throw sim::UserError("--jobs must be at least 1");
  std::vector<JobOutcome> out(jobs.size());
  std::map<pid_t, size_t> running;
  size_t next = 0;
  int finished = 0;
  const int total = static_cast<int>(jobs.size());
  auto finish = [&](size_t k) {
    ++finished;
    if (on_finish) on_finish(out[k], finished, total);
  };
  const StopSignals stop_signals;
  while (next < jobs.size() || !running.empty()) {
    if (g_stop_signal) {
      // Stopped: the running children get SIGTERM and are waited for (a validation child stops
      // with exit 130 before it writes its validation.csv, so `done` will not take it for done).
      const int sig = g_stop_signal;
      for (const auto& [pid, k] : running) kill(pid, SIGTERM);
      for (const auto& [pid, k] : running) {
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
      }
      throw sim::UserError("stopped by signal " + std::to_string(sig) + " with " + std::to_string(running.size()) +
                           " run(s) going: they were stopped too; the same command resumes from the finished ones");
    }
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const size_t k = next++;
      out[k].id = jobs[k].id;
      if (done(jobs[k])) {
        out[k].resumed = true;
        finish(k);
        continue;
      }
      const pid_t pid = spawn(jobs[k]);
      if (pid < 0) {
        out[k].exit_code = -1;
        finish(k);
        continue;
      }
      running[pid] = k;
    }
    if (running.empty()) continue;
    // Polled, so that a stop signal that reaches another thread is seen within 50 ms.
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      usleep(50000);
      continue;
    }
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t k = it->second;
    running.erase(it);
    out[k].exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    finish(k);
  }
  return out;
}

void write_job_list(const std::string& path, const std::vector<Job>& jobs) {
  std::ofstream f(path);
  if (!f) throw sim::UserError(path + ": cannot write the job list");
  for (const auto& j : jobs) {
    f << "mkdir -p " << quote(j.dir) << " &&";
    for (const auto& a : j.argv) f << " " << quote(a);
    f << " > " << quote(j.dir + "/job.log") << " 2>&1\n";
  }
}

}  // namespace calibration

#include "ibis/sweep/executor.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>

namespace ibis::sweep {
namespace {

using Clock = std::chrono::steady_clock;

/// Writes all of `s` to fd (retrying short writes); false on error.
bool writeAll(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

/// Reads one line (without '\n') from fd into `line`; false at end of input.
bool readLine(int fd, std::string& buffer, std::string& line) {
  for (;;) {
    const std::size_t nl = buffer.find('\n');
    if (nl != std::string::npos) {
      line = buffer.substr(0, nl);
      buffer.erase(0, nl + 1);
      return true;
    }
    char chunk[4096];
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer.append(chunk, static_cast<std::size_t>(n));
  }
}

/// The worker: reads task numbers (one per line) from `in`, answers "R <task> <wall_s> <row>" or
/// "E <task> <message>" on `out`, until the parent closes `in` or a task fails.
[[noreturn]] void workerMain(int in, int out, const std::vector<std::size_t>& tasks,
                             const std::function<std::string(std::size_t)>& row) {
  ::signal(SIGPIPE, SIG_IGN);
  std::string buffer, line;
  while (readLine(in, buffer, line)) {
    const std::size_t k = std::stoul(line);
    const auto t0 = Clock::now();
    std::string reply;
    int status = 0;
    try {
      const std::string r = row(tasks[k]);
      char head[64];
      std::snprintf(head, sizeof head, "R %zu %.6f ", k, std::chrono::duration<double>(Clock::now() - t0).count());
      reply = head + r + "\n";
    } catch (const std::exception& e) {
      std::string msg = e.what();
      for (char& c : msg)
        if (c == '\n') c = ' ';
      reply = "E " + std::to_string(k) + " " + msg + "\n";
      status = 3;
    } catch (...) {
      reply = "E " + std::to_string(k) + " unknown exception\n";
      status = 3;
    }
    if (!writeAll(out, reply) || status != 0) ::_exit(status != 0 ? status : 4);
  }
  ::_exit(0);
}

struct Worker {
  pid_t pid{-1};
  int to{-1}, from{-1};  ///< task pipe (parent writes), result pipe (parent reads)
  std::string buffer;
  bool busy{false};
};

}  // namespace

ExecutionReport execute(const std::vector<std::size_t>& tasks, const std::function<std::string(std::size_t)>& row,
                        const std::function<void(std::size_t, const std::string&)>& sink, const ExecutorOptions& opt) {
  ExecutionReport report;
  const auto t0 = Clock::now();
  if (tasks.empty()) return report;
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(tasks.size())));
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);  // nothing buffered is written twice by the children
  std::vector<Worker> workers(static_cast<std::size_t>(jobs));
  for (Worker& w : workers) {
    int down[2], up[2];
    if (::pipe(down) != 0 || ::pipe(up) != 0) throw ExecutionError("pipe() failed: " + std::string(std::strerror(errno)));
    w.pid = ::fork();
    if (w.pid < 0) throw ExecutionError("fork() failed: " + std::string(std::strerror(errno)));
    if (w.pid == 0) {
      for (const Worker& other : workers)  // the pipes of the workers forked before this one
        if (&other != &w && other.pid > 0) ::close(other.to), ::close(other.from);
      ::close(down[1]);
      ::close(up[0]);
      workerMain(down[0], up[1], tasks, row);
    }
    ::close(down[0]);
    ::close(up[1]);
    w.to = down[1];
    w.from = up[0];
  }

  std::size_t next_task = 0, next_out = 0;
  std::map<std::size_t, std::string> pending;  // finished rows waiting for their turn
  std::string failure;
  auto hand_out = [&](Worker& w) {
    if (!failure.empty() || next_task >= tasks.size() || w.to < 0) {
      if (w.to >= 0) ::close(w.to), w.to = -1;  // no more work: the worker exits at end of input
      w.busy = false;
      return;
    }
    w.busy = writeAll(w.to, std::to_string(next_task++) + "\n");
  };
  for (Worker& w : workers) hand_out(w);

  for (;;) {
    std::vector<pollfd> fds;
    std::vector<Worker*> who;
    for (Worker& w : workers)
      if (w.from >= 0) fds.push_back({w.from, POLLIN, 0}), who.push_back(&w);
    if (fds.empty()) break;
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw ExecutionError("poll() failed: " + std::string(std::strerror(errno)));
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = *who[i];
      std::string line;
      if (!readLine(w.from, w.buffer, line)) {  // the worker is gone
        ::close(w.from);
        w.from = -1;
        if (w.to >= 0) ::close(w.to), w.to = -1;
        if (w.busy && failure.empty()) failure = "a worker process died without reporting its episode";
        continue;
      }
      const std::size_t sp1 = line.find(' ', 2);
      const std::size_t k = std::stoul(line.substr(2, sp1 - 2));
      if (line[0] == 'E') {
        if (failure.empty()) failure = "episode " + std::to_string(tasks[k]) + " failed: " + line.substr(sp1 + 1);
        w.busy = false;
        continue;
      }
      const std::size_t sp2 = line.find(' ', sp1 + 1);
      if (opt.on_done) opt.on_done(tasks[k], static_cast<int>(&w - workers.data()), std::stod(line.substr(sp1 + 1, sp2 - sp1 - 1)));
      pending.emplace(k, line.substr(sp2 + 1));
      hand_out(w);
    }
    while (!pending.empty() && pending.begin()->first == next_out) {
      sink(tasks[next_out], pending.begin()->second);
      pending.erase(pending.begin());
      ++next_out;
      ++report.completed;
    }
  }
  int bad_exits = 0;
  for (Worker& w : workers) {
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++bad_exits;
  }
  report.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (failure.empty() && (bad_exits > 0 || next_out != tasks.size()))
    failure = "a worker process ended abnormally";
  if (!failure.empty())
    throw ExecutionError(failure + " (" + std::to_string(report.completed) + " of " + std::to_string(tasks.size()) +
                         " rows written in order; rerun with --resume)");
  return report;
}

}  // namespace ibis::sweep

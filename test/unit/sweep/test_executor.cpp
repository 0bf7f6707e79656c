// The worker pool: rows in task order whatever the number of workers, work handed out
// dynamically, a failing task reported by name without running the parent's code twice.
#include "ibis/sweep/executor.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace ibis::sweep {
namespace {

std::vector<std::size_t> range(std::size_t from, std::size_t to) {
  std::vector<std::size_t> v;
  for (std::size_t i = from; i < to; ++i) v.push_back(i);
  return v;
}

std::string rowOf(std::size_t i) {
  if (i < 4) std::this_thread::sleep_for(std::chrono::milliseconds(30));  // uneven work
  return "task " + std::to_string(i) + ",sq=" + std::to_string(i * i);
}

std::vector<std::string> runWith(int jobs, const std::vector<std::size_t>& tasks, std::vector<int>* workers = nullptr) {
  std::vector<std::string> rows;
  ExecutorOptions o;
  o.jobs = jobs;
  o.on_done = [workers](std::size_t, int w, double) {
    if (workers) workers->push_back(w);
  };
  execute(tasks, rowOf, [&rows](std::size_t, const std::string& r) { rows.push_back(r); }, o);
  return rows;
}

TEST(Executor, RowsComeInTaskOrderForAnyNumberOfWorkers) {
  const auto tasks = range(3, 23);
  const auto one = runWith(1, tasks);
  ASSERT_EQ(one.size(), tasks.size());
  for (std::size_t k = 0; k < tasks.size(); ++k) EXPECT_EQ(one[k], rowOf(tasks[k]) );
  EXPECT_EQ(runWith(3, tasks), one);
  EXPECT_EQ(runWith(40, tasks), one);  // more workers than tasks
}

TEST(Executor, WorkIsHandedOutToIdleWorkers) {
  // Task 0 takes 400 ms, the others almost nothing. Handed out on demand, the worker that took
  // task 0 is busy while the other one does (nearly) all the rest; striped (0, 2, 4, ... to the
  // first worker) it would do half of them.
  std::vector<std::pair<std::size_t, int>> done;
  ExecutorOptions o;
  o.jobs = 2;
  o.on_done = [&done](std::size_t t, int w, double) { done.emplace_back(t, w); };
  execute(range(0, 12),
          [](std::size_t i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(i == 0 ? 400 : 2));
            return std::to_string(i);
          },
          [](std::size_t, const std::string&) {}, o);
  ASSERT_EQ(done.size(), 12u);
  int slow_worker = -1;
  for (const auto& [t, w] : done)
    if (t == 0) slow_worker = w;
  int by_slow = 0;
  for (const auto& [t, w] : done) by_slow += w == slow_worker ? 1 : 0;
  EXPECT_LE(by_slow, 2);
}

TEST(Executor, AFailingTaskIsNamedAndStopsTheRun) {
  ExecutorOptions o;
  o.jobs = 2;
  std::vector<std::string> rows;
  try {
    execute(range(0, 50),
            [](std::size_t i) -> std::string {
              if (i == 7) throw std::runtime_error("boom at seven");
              return std::to_string(i);
            },
            [&rows](std::size_t, const std::string& r) { rows.push_back(r); }, o);
    FAIL() << "no error";
  } catch (const ExecutionError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("episode 7"), std::string::npos) << m;
    EXPECT_NE(m.find("boom at seven"), std::string::npos) << m;
  }
  ASSERT_LE(rows.size(), 7u);  // only rows before the failed task, in order
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k], std::to_string(k));
}

TEST(Executor, BufferedOutputIsNotWrittenTwice) {
  char path[] = "/tmp/ibis_executor_stdout_XXXXXX";
  const int fd = ::mkstemp(path);
  ASSERT_GE(fd, 0);
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  ::dup2(fd, STDOUT_FILENO);
  std::printf("marker-before-fork ");  // still in the stdio buffer when the workers are forked
  ExecutorOptions o;
  o.jobs = 3;
  execute(range(0, 6), [](std::size_t i) { return std::to_string(i); }, [](std::size_t, const std::string&) {}, o);
  std::fflush(stdout);
  ::dup2(saved, STDOUT_FILENO);
  ::close(saved);
  ::close(fd);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  ::unlink(path);
  const std::string out = ss.str();
  EXPECT_EQ(out, "marker-before-fork ");
}

}  // namespace
}  // namespace ibis::sweep

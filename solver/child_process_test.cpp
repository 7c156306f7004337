#include "solver/child_process.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <ctime>
#include <thread>

#include <unistd.h>

#include "solver/interrupt.hpp"

namespace hydro {
namespace {

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

TEST(ChildProcess, ReturnsWhatTheChildReturnedWithItsCpuTime) {
  const ChildOutcome out = in_child_process(
      [] {
        // 0.2 s from the request on: what the child used before it is not the call's.
        const double start = process_cpu_seconds();
        while (process_cpu_seconds() - start < 0.2) {
        }
        return std::string("result\0with a zero byte", 23);
      },
      60);
  ASSERT_TRUE(out.bytes) << out.why;
  EXPECT_EQ(*out.bytes, std::string("result\0with a zero byte", 23));
  // The call's CPU time includes the child's 0.2 s (both read from the child's clock).
  EXPECT_GE(out.cpu_s, 0.2 - 1e-9);
}

TEST(ChildProcess, AChildThatDiesOfASignalIsAReasonNotACrash) {
  const ChildOutcome out = in_child_process(
      [] {
        std::raise(SIGSEGV);
        return std::string("never");
      },
      60);
  EXPECT_FALSE(out.bytes);
  EXPECT_EQ(out.why, "died of signal " + std::to_string(SIGSEGV));
}

TEST(ChildProcess, AnEmptyAnswerIsAnAnswerAnExitIsAReason) {
  EXPECT_EQ(in_child_process([] { return std::string(); }, 60).bytes, std::string());
  const ChildOutcome out = in_child_process(
      [] {
        ::_exit(3);
        return std::string("never");
      },
      60);
  EXPECT_FALSE(out.bytes);
  EXPECT_EQ(out.why, "ended with exit status 3");
}

TEST(ChildProcess, KeepsItsStateBetweenRequestsAndStartsAfreshAfterADeath) {
  int served = 0;  // the child's copy counts
  ChildProcess child([&](const std::string& request) {
    if (request == "die") std::raise(SIGKILL);
    return request + std::to_string(++served);
  });
  EXPECT_EQ(child.call("a", 60).bytes, "a1");
  EXPECT_EQ(child.call("b", 60).bytes, "b2");
  EXPECT_EQ(child.call("die", 60).why, "died of signal " + std::to_string(SIGKILL));
  EXPECT_EQ(child.call("c", 60).bytes, "c1");  // a new child, from the parent's memory
  EXPECT_EQ(served, 0);
}

TEST(ChildProcess, IsKilledAfterItsSecondsOrWhenAbandoned) {
  auto forever = [] {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    return std::string();
  };
  EXPECT_EQ(in_child_process(forever, 1).why, "was still running after 1 s");
  int polls = 0;
  EXPECT_EQ(in_child_process(forever, 600, [&] { return ++polls == 3; }).why, "was abandoned");
  EXPECT_EQ(polls, 3);
}

TEST(ChildProcess, AStopRequestKillsTheChildAndThrowsInterrupted) {
  stop_signal() = SIGTERM;
  EXPECT_THROW(in_child_process([] { return std::string("x"); }, 600), Interrupted);
  stop_signal() = 0;
}

}  // namespace
}  // namespace hydro

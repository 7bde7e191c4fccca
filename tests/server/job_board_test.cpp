// The daemon's job logic in-process, without DDS: admission and BUSY, one plan per request id
// (held and cached repeats), cancellation in each state, shutdown, and the bounded result cache.
#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "job_board.hpp"

namespace momentum::server {
namespace {

using Board = JobBoard<int, std::string>;  // reply address: a number; cached result: a string

Board::JobT job(const std::string& id, const std::string& family = "reach", int reply = 0,
                const std::string& client = "client", size_t fingerprint = 7) {
  Board::JobT j;
  j.key = jobKey(client, id);
  j.client_id = client;
  j.fingerprint = fingerprint;
  j.request_id = id;
  j.task.set_name(family);
  j.reply = reply;
  j.received = std::chrono::steady_clock::now();
  return j;
}

TEST(JobBoard, QueuesUntilTheLimitThenAnswersBusy) {
  Board board(1, 2, 8);
  HeldJob held;
  EXPECT_EQ(board.admit(job("a"), &held), Admission::kQueued);
  EXPECT_EQ(held.request_id, "a");
  EXPECT_EQ(held.worker, -1);
  EXPECT_EQ(board.admit(job("b"), &held), Admission::kQueued);
  EXPECT_EQ(board.admit(job("c"), &held), Admission::kBusy);
  EXPECT_EQ(board.queued(), 2u);
  EXPECT_EQ(board.held(), 2u) << "a BUSY job is not held";
}

TEST(JobBoard, ACopyOfARequestAnsweredBusyIsBusyAgainNotPlanned) {
  // A client re-sends a request it has heard nothing about for 2 s; under a flood its BUSY answer
  // comes later than that, and the copy found room in the queue: planned for nobody.
  Board board(1, 1, 8);
  HeldJob held;
  std::string cached;
  ASSERT_EQ(board.admit(job("a"), &held), Admission::kQueued);
  ASSERT_EQ(board.admit(job("b"), &held), Admission::kBusy);
  bool cancelled = false;
  ASSERT_TRUE(board.take(0, "", &cancelled));  // the queue has room again
  EXPECT_EQ(board.arrive(jobKey("client", "b"), 7, &cached, &held), Arrival::kBusyAgain);
  EXPECT_EQ(board.arrive(jobKey("client", "c"), 7, &cached, &held), Arrival::kNew);
}

TEST(JobBoard, ARepeatOfAHeldJobIsNotPlannedTwice) {
  Board board(1, 4, 8);
  HeldJob held;
  ASSERT_EQ(board.admit(job("a"), &held), Admission::kQueued);
  std::string cached;
  EXPECT_EQ(board.arrive(jobKey("client", "a"), 7, &cached, &held), Arrival::kHeld);
  EXPECT_EQ(board.admit(job("a"), &held), Admission::kHeld);
  EXPECT_EQ(board.queued(), 1u);

  bool cancelled = true;
  auto taken = board.take(0, "", &cancelled);
  ASSERT_TRUE(taken);
  EXPECT_FALSE(cancelled);
  EXPECT_EQ(board.busy(), 1);
  EXPECT_EQ(board.arrive(jobKey("client", "a"), 7, &cached, &held), Arrival::kHeld);
  EXPECT_EQ(held.worker, 0) << "running on worker 0";
  ASSERT_EQ(board.running().size(), 1u);
}

TEST(JobBoard, AFinishedJobsRepeatIsAnsweredFromTheBoundedCache) {
  Board board(1, 4, 2);
  HeldJob held;
  bool cancelled = false;
  for (const char* id : {"a", "b", "c"}) {
    ASSERT_EQ(board.admit(job(id), &held), Admission::kQueued);
    auto taken = board.take(0, "", &cancelled);
    ASSERT_TRUE(taken);
    const std::string result = std::string("plan of ") + id;
    board.finish(taken->key, 7, &result);
  }
  EXPECT_EQ(board.busy(), 0);
  EXPECT_EQ(board.held(), 0u);
  std::string cached;
  EXPECT_EQ(board.arrive(jobKey("client", "c"), 7, &cached, &held), Arrival::kCached);
  EXPECT_EQ(cached, "plan of c");
  EXPECT_EQ(board.arrive(jobKey("client", "b"), 7, &cached, &held), Arrival::kCached);
  EXPECT_EQ(board.arrive(jobKey("client", "a"), 7, &cached, &held), Arrival::kNew)
      << "the oldest result left the cache of 2";
}

TEST(JobBoard, CancelsAQueuedJobByRemovingIt) {
  Board board(1, 4, 8);
  HeldJob held;
  ASSERT_EQ(board.admit(job("a"), &held), Admission::kQueued);
  ASSERT_EQ(board.admit(job("b"), &held), Admission::kQueued);
  std::optional<Board::JobT> removed;
  EXPECT_EQ(board.cancel(jobKey("client", "a"), "", &removed), Cancellation::kRemovedFromQueue);
  ASSERT_TRUE(removed);
  EXPECT_EQ(removed->request_id, "a");
  EXPECT_EQ(board.queued(), 1u);
  EXPECT_EQ(board.cancel(jobKey("client", "a"), "", &removed), Cancellation::kNotHeld);
  EXPECT_EQ(board.cancel(jobKey("other", "b"), "", &removed), Cancellation::kNotHeld)
      << "another client's id does not match";
}

TEST(JobBoard, OnlyTheOwnerCancels) {
  Board board(1, 4, 8);
  HeldJob held;
  bool cancelled = false;
  Board::JobT queued = job("a"), running = job("b");
  queued.owner = running.owner = "participant-1";
  ASSERT_EQ(board.admit(std::move(running), &held), Admission::kQueued);
  EXPECT_EQ(held.owner, "participant-1");
  ASSERT_TRUE(board.take(0, "", &cancelled));
  ASSERT_EQ(board.admit(std::move(queued), &held), Admission::kQueued);
  std::optional<Board::JobT> removed;
  EXPECT_EQ(board.cancel(jobKey("client", "a"), "participant-2", &removed), Cancellation::kNotOwner);
  EXPECT_FALSE(removed);
  EXPECT_EQ(board.queued(), 1u) << "another participant's cancel leaves the queued job";
  EXPECT_EQ(board.cancel(jobKey("client", "b"), "participant-2", &removed), Cancellation::kNotOwner);
  EXPECT_FALSE(board.cancelFlag(0)->load()) << "another participant's cancel leaves the running job";
  EXPECT_EQ(board.cancel(jobKey("client", "b"), "", &removed), Cancellation::kNotOwner)
      << "no identity is not the owner's";
  EXPECT_EQ(board.cancel(jobKey("client", "a"), "participant-1", &removed), Cancellation::kRemovedFromQueue);
  EXPECT_EQ(board.cancel(jobKey("client", "b"), "participant-1", &removed), Cancellation::kRunning);
  EXPECT_TRUE(board.cancelFlag(0)->load());
}

TEST(JobBoard, CancelsARunningJobThroughItsWorkersFlagOnly) {
  Board board(2, 4, 8);
  HeldJob held;
  bool cancelled = false;
  ASSERT_EQ(board.admit(job("a"), &held), Admission::kQueued);
  ASSERT_TRUE(board.take(1, "", &cancelled));
  std::optional<Board::JobT> removed;
  EXPECT_EQ(board.cancel(jobKey("client", "a"), "", &removed), Cancellation::kRunning);
  EXPECT_TRUE(board.cancelFlag(1)->load());
  EXPECT_FALSE(board.cancelFlag(0)->load());
  // The flag does not carry over to the worker's next job.
  board.finish(jobKey("client", "a"), 7, nullptr);
  ASSERT_EQ(board.admit(job("b"), &held), Admission::kQueued);
  ASSERT_TRUE(board.take(1, "", &cancelled));
  EXPECT_FALSE(cancelled);
  EXPECT_FALSE(board.cancelFlag(1)->load());
}

TEST(JobBoard, WorkersPreferTheirOwnFamilyThenTheOldestJob) {
  Board board(1, 4, 8);
  HeldJob held;
  bool cancelled = false;
  ASSERT_EQ(board.admit(job("a", "reach"), &held), Admission::kQueued);
  ASSERT_EQ(board.admit(job("b", "base"), &held), Admission::kQueued);
  EXPECT_EQ(board.take(0, "base", &cancelled)->request_id, "b");
  EXPECT_EQ(board.take(0, "base", &cancelled)->request_id, "a");
}

TEST(JobBoard, ARequesterWithFewerRunningJobsGoesFirst) {
  // Client A's burst of three came first; B's one job must not wait for all of them.
  Board board(2, 8, 8);
  HeldJob held;
  bool cancelled = false;
  for (const char* id : {"a1", "a2", "a3"}) ASSERT_EQ(board.admit(job(id, "reach", 0, "A"), &held), Admission::kQueued);
  ASSERT_EQ(board.admit(job("b1", "base", 0, "B"), &held), Admission::kQueued);
  EXPECT_EQ(board.take(0, "reach", &cancelled)->request_id, "a1");
  EXPECT_EQ(board.take(1, "reach", &cancelled)->request_id, "b1") << "A runs one, B none: B's, even of another family";
  // Both run one: the worker's own family, then the oldest.
  board.finish(jobKey("B", "b1"), 7, nullptr);
  EXPECT_EQ(board.take(1, "base", &cancelled)->request_id, "a2");
}

TEST(JobBoard, FairnessCountsTheRequesterNotTheClientIdItClaims) {
  // One participant under many client ids is one requester.
  Board board(2, 8, 8);
  HeldJob held;
  bool cancelled = false;
  auto owned = [](const std::string& id, const std::string& client, const std::string& owner) {
    auto j = job(id, "reach", 0, client);
    j.owner = owner;
    return j;
  };
  ASSERT_EQ(board.admit(owned("x1", "x", "participant-1"), &held), Admission::kQueued);
  ASSERT_EQ(board.admit(owned("y1", "y", "participant-1"), &held), Admission::kQueued);
  ASSERT_EQ(board.admit(owned("z1", "z", "participant-2"), &held), Admission::kQueued);
  EXPECT_EQ(board.take(0, "reach", &cancelled)->request_id, "x1");
  EXPECT_EQ(board.take(1, "reach", &cancelled)->request_id, "z1");
}

TEST(JobBoard, ShutdownHandsBackTheQueuedJobsAndCancelsTheRunningOnes) {
  Board board(2, 4, 8);
  HeldJob held;
  bool cancelled = false;
  ASSERT_EQ(board.admit(job("a"), &held), Admission::kQueued);
  ASSERT_TRUE(board.take(0, "", &cancelled));
  ASSERT_EQ(board.admit(job("b"), &held), Admission::kQueued);
  ASSERT_EQ(board.admit(job("c"), &held), Admission::kQueued);
  const auto left = board.shutdown();
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].request_id, "b");
  EXPECT_EQ(left[1].request_id, "c");
  EXPECT_TRUE(board.cancelFlag(0)->load());
  EXPECT_FALSE(board.accepting());
  std::string cached;
  EXPECT_EQ(board.arrive(jobKey("client", "d"), 7, &cached, &held), Arrival::kShuttingDown);
  EXPECT_EQ(board.admit(job("d"), &held), Admission::kShuttingDown);
  EXPECT_FALSE(board.take(1, "", &cancelled)) << "a worker waiting for a job returns";
  EXPECT_EQ(board.held(), 1u) << "only the running job";
}

TEST(JobBoard, AWaitingWorkerWakesForANewJobAndForShutdown) {
  Board board(1, 4, 8);
  bool cancelled = false;
  auto first = std::async(std::launch::async, [&] { return board.take(0, "", &cancelled); });
  HeldJob held;
  ASSERT_EQ(board.admit(job("a"), &held), Admission::kQueued);
  auto taken = first.get();
  ASSERT_TRUE(taken);
  EXPECT_EQ(taken->request_id, "a");
  bool second_cancelled = false;
  auto second = std::async(std::launch::async, [&] { return board.take(0, "", &second_cancelled); });
  board.shutdown();
  EXPECT_FALSE(second.get());
}

TEST(JobBoard, ClientAndRequestIdsArePairedWhateverTheyHold) {
  // "K" + "x/y" and "K/x" + "y" were one key when the two were joined with '/'.
  EXPECT_NE(jobKey("K", "x/y"), jobKey("K/x", "y"));
  EXPECT_NE(jobKey("a", "bc"), jobKey("ab", "c"));
  Board board(1, 4, 8);
  HeldJob held;
  ASSERT_EQ(board.admit(job("x/y", "reach", 0, "K"), &held), Admission::kQueued);
  EXPECT_EQ(board.admit(job("y", "reach", 0, "K/x"), &held), Admission::kQueued) << "another client's job";
}

TEST(JobBoard, AnIdReusedForAnotherTaskIsAConflictNotARetry) {
  Board board(1, 4, 8);
  HeldJob held;
  std::string cached;
  bool cancelled = false;
  ASSERT_EQ(board.admit(job("a", "reach", 0, "client", 7), &held), Admission::kQueued);
  EXPECT_EQ(board.arrive(jobKey("client", "a"), 8, &cached, &held), Arrival::kConflict) << "while queued";
  EXPECT_EQ(board.arrive(jobKey("client", "a"), 7, &cached, &held), Arrival::kHeld) << "the same task: a retry";
  auto taken = board.take(0, "", &cancelled);
  ASSERT_TRUE(taken);
  const std::string result = "plan";
  board.finish(taken->key, taken->fingerprint, &result);
  EXPECT_EQ(board.arrive(jobKey("client", "a"), 8, &cached, &held), Arrival::kConflict) << "once finished";
  EXPECT_EQ(board.arrive(jobKey("client", "a"), 7, &cached, &held), Arrival::kCached);
  EXPECT_EQ(cached, "plan");
}

}  // namespace
}  // namespace momentum::server

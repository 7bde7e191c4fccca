#include "replan_planner.hpp"

#include <atomic>
#include <future>
#include <stdexcept>

#include "momentum/client/client.hpp"
#include "momentum/planner/planner.hpp"

namespace momentum::controller::app {

namespace {

class InProcessPlanner final : public ReplanPlanner {
 public:
  explicit InProcessPlanner(const Model& model) : planner_(model, 1) {}
  ~InProcessPlanner() override { abandon(); }

  void start(const task::Task& task) override {
    cancel_ = false;
    solving_ = std::async(std::launch::async, [this, task] { return planner_.plan(task, &cancel_); });
  }

  std::optional<plan::Plan> poll(std::chrono::milliseconds wait) override {
    if (!solving_.valid() || solving_.wait_for(wait) != std::future_status::ready) return std::nullopt;
    return solving_.get();
  }

  void abandon() override {
    if (!solving_.valid()) return;
    cancel_ = true;
    solving_.wait();  // the Planner is this thread's again only when its solve has stopped
    solving_ = {};
  }

  std::string name() const override { return "in-process"; }

 private:
  Planner planner_;
  std::atomic<bool> cancel_{false};
  std::future<plan::Plan> solving_;
};

class DaemonPlanner final : public ReplanPlanner {
 public:
  DaemonPlanner(int domain, const std::string& profile, const std::string& model_hash,
                std::chrono::milliseconds wait_for_daemon)
      : client_(domain, profile, "", optionsFor(model_hash)) {
    if (!client_.waitForDaemon(wait_for_daemon)) {
      throw std::runtime_error("no momentumd answered on domain " + std::to_string(domain) + " within " +
                               std::to_string(wait_for_daemon.count()) + " ms (serving the model hash " + model_hash +
                               ")");
    }
  }
  ~DaemonPlanner() override { abandon(); }

  void start(const task::Task& task) override { submission_ = client_.submit(task); }

  std::optional<plan::Plan> poll(std::chrono::milliseconds wait) override {
    if (!submission_.plan.valid()) return std::nullopt;
    if (submission_.plan.wait_for(wait) == std::future_status::ready) return submission_.plan.get();
    // The client library decides when nobody is left to answer (no daemon alive, failover over).
    if (client_.daemons().empty()) return client_.wait(submission_, std::chrono::milliseconds(0));
    return std::nullopt;
  }

  void abandon() override {
    if (!submission_.plan.valid()) return;
    client_.cancel(submission_.request_id);
    client_.wait(submission_, std::chrono::milliseconds(0));  // forgotten: a late answer is dropped
    submission_ = {};
  }

  std::string name() const override {
    std::string names;
    for (const auto& d : client_.daemons()) names += (names.empty() ? "" : ", ") + d.daemon_id;
    return "momentumd " + names;
  }

 private:
  static client::ClientOptions optionsFor(const std::string& model_hash) {
    client::ClientOptions o;
    o.model_hash = model_hash;
    return o;
  }

  client::Client client_;
  client::Submission submission_;
};

}  // namespace

std::unique_ptr<ReplanPlanner> inProcessPlanner(const Model& model) {
  return std::make_unique<InProcessPlanner>(model);
}

std::unique_ptr<ReplanPlanner> daemonPlanner(int domain, const std::string& profile, const std::string& model_hash,
                                             std::chrono::milliseconds wait_for_daemon) {
  return std::make_unique<DaemonPlanner>(domain, profile, model_hash, wait_for_daemon);
}

plan::Plan awaitAnswer(ReplanPlanner& planner) {
  while (true) {
    if (auto plan = planner.poll(std::chrono::milliseconds(100))) return std::move(*plan);
  }
}

plan::Plan solveNow(ReplanPlanner& planner, const task::Task& task) {
  planner.start(task);
  return awaitAnswer(planner);
}

}  // namespace momentum::controller::app

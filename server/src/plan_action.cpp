#include "plan_action.hpp"

#include <fastdds/rtps/common/WriteParams.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>

#include "momentum/transport/take_each.hpp"

namespace momentum::server {

using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::DataWriter;
using eprosima::fastdds::dds::SampleInfo;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::SampleIdentity;
using transport::Channel;
namespace action = momentum_msgs::action::dds_;
namespace status = action_msgs::msg::dds_::GoalStatus_Constants;
namespace cancel_code = action_msgs::srv::dds_::CancelGoal_Response_Constants;

namespace {

constexpr size_t kMaxWaitingPerGoal = 16;

std::string ownerOf(const SampleInfo& info) {
  const auto& prefix = info.sample_identity.writer_guid().guidPrefix.value;
  return {reinterpret_cast<const char*>(prefix), sizeof(prefix)};
}

builtin_interfaces::msg::dds_::Time_ now() {
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  builtin_interfaces::msg::dds_::Time_ t;
  t.sec(static_cast<int32_t>(ns / 1000000000));
  t.nanosec(static_cast<uint32_t>(ns % 1000000000));
  return t;
}

bool isZero(const builtin_interfaces::msg::dds_::Time_& t) { return t.sec() == 0 && t.nanosec() == 0; }
bool notAfter(const builtin_interfaces::msg::dds_::Time_& a, const builtin_interfaces::msg::dds_::Time_& b) {
  return a.sec() < b.sec() || (a.sec() == b.sec() && a.nanosec() <= b.nanosec());
}

bool terminal(int8_t s) {
  return s == status::STATUS_SUCCEEDED || s == status::STATUS_CANCELED || s == status::STATUS_ABORTED;
}

int8_t statusOf(const momentum_msgs::msg::dds_::PlanResult_& result) {
  if (result.status() == momentum_msgs::msg::dds_::PlanResult_Constants::OK) return status::STATUS_SUCCEEDED;
  if (result.status() == momentum_msgs::msg::dds_::PlanResult_Constants::CANCELLED) return status::STATUS_CANCELED;
  return status::STATUS_ABORTED;
}

}  // namespace

std::string goalHex(const GoalId& id) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const uint8_t b : id) {
    out += kHex[b >> 4];
    out += kHex[b & 0xf];
  }
  return out;
}

std::optional<GoalId> goalFromHex(const std::string& hex) {
  if (hex.size() != 32) return std::nullopt;
  GoalId id{};
  for (size_t i = 0; i < 32; ++i) {
    const char c = hex[i];
    const int v = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (v < 0) return std::nullopt;
    id[i / 2] = static_cast<uint8_t>(id[i / 2] << 4 | v);
  }
  return id;
}

PlanActionServer::PlanActionServer(transport::DdsNode& node, PlanActionHandlers handlers)
    : handlers_(std::move(handlers)),
      send_goal_replies_(node, transport::Channel::kActionSendGoalReply),
      get_result_replies_(node, transport::Channel::kActionGetResultReply),
      cancel_replies_(node, transport::Channel::kActionCancelGoalReply) {
  feedback_writer_ = node.writer(Channel::kActionFeedback);
  status_writer_ = node.writer(Channel::kActionStatus);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishStatus();  // an empty array: the server is there
  }
  get_result_reader_ = node.reader(Channel::kActionGetResult, this);
  cancel_reader_ = node.reader(Channel::kActionCancelGoal, this);
  send_goal_reader_ = node.reader(Channel::kActionSendGoal, this);
}

void PlanActionServer::detach() {
  for (auto* r : {send_goal_reader_, get_result_reader_, cancel_reader_}) {
    if (r != nullptr) r->set_listener(nullptr);
  }
}

void PlanActionServer::on_data_available(DataReader* reader) {
  // By topic: a reader's first samples may come before its member is set (transport::readsChannel).
  if (transport::readsChannel(reader, Channel::kActionSendGoal)) {
    onSendGoal(reader);
  } else if (transport::readsChannel(reader, Channel::kActionGetResult)) {
    onGetResult(reader);
  } else if (transport::readsChannel(reader, Channel::kActionCancelGoal)) {
    onCancelGoal(reader);
  }
}

void PlanActionServer::on_subscription_matched(DataReader* reader,
                                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) {
  if (!transport::readsChannel(reader, Channel::kActionSendGoal) || info.current_count_change >= 0) return;
  GUID_t writer;
  eprosima::fastrtps::rtps::iHandle2GUID(writer, info.last_publication_handle);
  handlers_.requester_gone(writer);
}

void PlanActionServer::onSendGoal(DataReader* reader) {
  transport::takeEach<action::Plan_SendGoal_Request_>(
      reader, [&](const action::Plan_SendGoal_Request_& request, const SampleInfo& info) {
        const GoalId id = request.goal_id().uuid();
        const SampleIdentity to = replyIdentity(info);
        const std::string owner = ownerOf(info);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          const auto known = goals_.find(id);
          if (known != goals_.end()) {
            // A client's re-send of a goal this daemon took (or is taking): the same answer.
            if (known->second.accepted && known->second.owner == owner) {
              action::Plan_SendGoal_Response_ response;
              response.accepted(true);
              response.stamp(known->second.stamp);
              send_goal_replies_.send(response, to);
            }
            return;
          }
          Goal goal;
          goal.status = status::STATUS_ACCEPTED;
          goal.owner = owner;
          goal.stamp = now();
          goals_.emplace(id, std::move(goal));
        }
        // Not under the lock: the daemon may answer the goal at once (finished()).
        const GoalOutcome outcome = handlers_.submit(id, request.goal(), owner);
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = goals_.find(id);
        if (it == goals_.end()) return;
        if (outcome == GoalOutcome::kIgnored) {
          goals_.erase(it);
          return;
        }
        action::Plan_SendGoal_Response_ response;
        response.accepted(outcome == GoalOutcome::kAccepted);
        response.stamp(it->second.stamp);
        if (outcome == GoalOutcome::kRejected) {
          goals_.erase(it);
        } else {
          it->second.accepted = true;
        }
        send_goal_replies_.send(response, to);
        if (outcome == GoalOutcome::kAccepted) {
          forgetOldest();
          publishStatus();
        }
      });
}

void PlanActionServer::answerResult(const Goal& goal, const SampleIdentity& to) {
  action::Plan_GetResult_Response_ response;
  response.status(goal.status);
  if (goal.result) response.result().result(*goal.result);
  get_result_replies_.send(response, to);
}

void PlanActionServer::onGetResult(DataReader* reader) {
  transport::takeEach<action::Plan_GetResult_Request_>(
      reader, [&](const action::Plan_GetResult_Request_& request, const SampleInfo& info) {
        const SampleIdentity to = replyIdentity(info);
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = goals_.find(request.goal_id().uuid());
        if (it == goals_.end() || !it->second.accepted) {
          // Not a goal of this daemon's: maybe another's, which answers; alone, say unknown.
          if (!handlers_.has_peers()) {
            Goal unknown;
            unknown.status = status::STATUS_UNKNOWN;
            answerResult(unknown, to);
          }
          return;
        }
        if (terminal(it->second.status)) {
          answerResult(it->second, to);
        } else if (it->second.waiting.size() < kMaxWaitingPerGoal) {
          it->second.waiting.push_back(to);
        }
      });
}

void PlanActionServer::onCancelGoal(DataReader* reader) {
  transport::takeEach<action_msgs::srv::dds_::CancelGoal_Request_>(
      reader, [&](const action_msgs::srv::dds_::CancelGoal_Request_& request, const SampleInfo& info) {
        const SampleIdentity to = replyIdentity(info);
        const std::string owner = ownerOf(info);
        const GoalId& id = request.goal_info().goal_id().uuid();
        const bool by_id = std::any_of(id.begin(), id.end(), [](uint8_t b) { return b != 0; });
        const auto& before = request.goal_info().stamp();
        std::vector<GoalId> cancelling;
        action_msgs::srv::dds_::CancelGoal_Response_ response;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          // rcl_action's rules: a goal id alone cancels that goal; a stamp alone every goal accepted
          // at or before it; both, the two; neither, every goal. Only the requester's own goals.
          bool found = false, ended = false, others = false;
          for (auto& [gid, goal] : goals_) {
            if (!goal.accepted) continue;
            const bool named = by_id && gid == id;
            const bool chosen =
                named || (!by_id && isZero(before)) || (!isZero(before) && notAfter(goal.stamp, before));
            if (!chosen) continue;
            if (named) found = true;
            if (goal.owner != owner) {
              others = true;
              continue;
            }
            if (terminal(goal.status)) {
              if (named) ended = true;
              continue;
            }
            goal.status = status::STATUS_CANCELING;
            action_msgs::msg::dds_::GoalInfo_ canceling;
            canceling.goal_id().uuid(gid);
            canceling.stamp(goal.stamp);
            response.goals_canceling().push_back(canceling);
            cancelling.push_back(gid);
          }
          if (!cancelling.empty()) {
            response.return_code(cancel_code::ERROR_NONE);
          } else if (by_id && !found && isZero(before)) {
            if (handlers_.has_peers()) return;  // another daemon's goal, perhaps
            response.return_code(cancel_code::ERROR_UNKNOWN_GOAL_ID);
          } else if (ended) {
            response.return_code(cancel_code::ERROR_GOAL_TERMINATED);
          } else {
            if (!found && !others && handlers_.has_peers()) return;  // none here: the others answer
            response.return_code(cancel_code::ERROR_REJECTED);
          }
          cancel_replies_.send(response, to);
          if (!cancelling.empty()) publishStatus();
        }
        for (const auto& gid : cancelling) handlers_.cancel(gid, owner);
      });
}

void PlanActionServer::executing(const GoalId& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = goals_.find(id);
  if (it == goals_.end() || it->second.status != status::STATUS_ACCEPTED) return;
  it->second.status = status::STATUS_EXECUTING;
  if (it->second.accepted) publishStatus();
}

void PlanActionServer::finished(const GoalId& id, const momentum_msgs::msg::dds_::PlanResult_& result) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = goals_.find(id);
  if (it == goals_.end() || terminal(it->second.status)) return;
  Goal& goal = it->second;
  goal.status = statusOf(result);
  goal.result = result;
  goal.finished_at = std::chrono::steady_clock::now();
  for (const auto& to : goal.waiting) answerResult(goal, to);
  goal.waiting.clear();
  if (goal.accepted) publishStatus();
}

void PlanActionServer::feedback(const GoalId& id, const momentum_msgs::msg::dds_::Progress_& progress) {
  action::Plan_FeedbackMessage_ message;
  message.goal_id().uuid(id);
  message.feedback().progress(progress);
  std::lock_guard<std::mutex> lock(mutex_);
  feedback_writer_->write(&message);
}

void PlanActionServer::poll() {
  const size_t dropped = send_goal_replies_.poll() + get_result_replies_.poll() + cancel_replies_.poll();
  if (dropped > 0) spdlog::warn("Plan action: dropped {} repl(ies) whose client reader never matched", dropped);
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  bool forgot = false;
  for (auto it = goals_.begin(); it != goals_.end();) {
    if (terminal(it->second.status) && now - it->second.finished_at > kResultRetention) {
      it = goals_.erase(it);
      forgot = true;
    } else {
      ++it;
    }
  }
  if (forgot) publishStatus();
}

void PlanActionServer::forgetOldest() {
  size_t finished = 0;
  for (const auto& [id, goal] : goals_) finished += terminal(goal.status) ? 1 : 0;
  while (finished > kMaxFinishedGoals) {
    auto oldest = goals_.end();
    for (auto it = goals_.begin(); it != goals_.end(); ++it) {
      if (terminal(it->second.status) &&
          (oldest == goals_.end() || it->second.finished_at < oldest->second.finished_at)) {
        oldest = it;
      }
    }
    goals_.erase(oldest);
    --finished;
  }
}

void PlanActionServer::publishStatus() {
  action_msgs::msg::dds_::GoalStatusArray_ array;
  for (const auto& [id, goal] : goals_) {
    if (!goal.accepted) continue;
    action_msgs::msg::dds_::GoalStatus_ s;
    s.goal_info().goal_id().uuid(id);
    s.goal_info().stamp(goal.stamp);
    s.status(goal.status);
    array.status_list().push_back(s);
  }
  status_writer_->write(&array);
}

}  // namespace momentum::server

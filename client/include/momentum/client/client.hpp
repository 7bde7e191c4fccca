#pragma once
// The Momentum client library: discovers momentumd daemons from their heartbeats and sends them
// plan requests over DDS; each reply reaches only this client. A request that goes unanswered is
// re-sent with the same request id (daemons plan each id once and answer repeats from a cache),
// and moved to another live daemon when its daemon stops sending heartbeats.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "momentum/plan.pb.h"
#include "momentum/task.pb.h"
#include "momentum/transport/convert.hpp"
#include "momentum/transport/dds_node.hpp"
#include "momentum/transport/listener_gate.hpp"

namespace momentum::client {

struct DaemonInfo {
  std::string daemon_id;
  std::string version;
  std::string model_name, model_hash;  // the robot model it serves (momentum::modelIdentity)
  unsigned workers = 0, workers_busy = 0, queue_depth = 0, queue_limit = 0;
  unsigned long long jobs_done = 0, jobs_failed = 0;
  double uptime = 0.0;
  bool accepting = false;
  std::chrono::steady_clock::time_point last_seen;
  std::string participant;  // its DDS participant's GUID prefix (opaque bytes)
};

struct JobProgress {
  enum class State { kQueued = 1, kRunning = 2 };
  std::string request_id;
  std::string daemon_id;
  State state = State::kQueued;
  int iteration = 0;
  double objective = 0.0;
  double infeasibility = 0.0;
  double elapsed = 0.0;  // s since the daemon received the request
};

// A request in flight: its id and the future that receives its plan.
struct Submission {
  std::string request_id;
  std::future<plan::Plan> plan;
};

struct ClientOptions {
  // Re-send a request after this long without a word about it (result or progress).
  std::chrono::milliseconds resend_after{2000};
  // A daemon that has not acknowledged a request (its first progress report) this long after it
  // was sent, has said nothing about any other of ours lately and whose heartbeat shows no work,
  // is avoided, and the request goes to another daemon: a heartbeat alone does not make a daemon
  // (any participant can publish one).
  std::chrono::milliseconds ack_deadline{1000};
  // Only daemons serving this model (momentum::modelIdentity's hash) plan this client's requests
  // (the request carries it; a daemon of another model refuses it). "" = any model.
  std::string model_hash;
  // A daemon not heard from for this long is taken as gone; its requests move to another.
  std::chrono::milliseconds daemon_timeout{3000};
  // A job handed back by a stopping daemon (SHUTTING_DOWN) waits this long for another daemon to
  // take it (the new one of a rolling restart may still be starting, or not yet heard from);
  // then the SHUTTING_DOWN answer is final.
  std::chrono::milliseconds failover_wait{10000};
  // After an interrupted wait cancels its job: how long the daemon's answer is awaited.
  std::chrono::milliseconds cancel_wait{5000};
  // The client's DDS lease: the others take a participant they have not heard from for this long
  // as gone (a killed client's jobs are cancelled sooner, by its liveliness writer: 1 s, see
  // transport::Channel::kClientLiveliness). Announced four times a lease. Zero: the
  // Fast DDS profile's (its default is 20 s; a profile can set a shorter leaseDuration). A 1 s
  // lease here made a live client under ASan on the loaded CI machine hear no daemon for 3 s.
  std::chrono::milliseconds lease{0};
};

class Client : public eprosima::fastdds::dds::DataReaderListener {
  // Which participants have a reader matched to the request writer: only those can be daemons.
  class RequestReaders : public eprosima::fastdds::dds::DataWriterListener {
   public:
    void on_publication_matched(eprosima::fastdds::dds::DataWriter* writer,
                                const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
    bool has(const std::string& participant) const;

   private:
    mutable std::mutex mutex_;
    std::map<std::string, int> readers_;  // GUID prefix → matched readers
  };

 public:
  using ProgressCallback = std::function<void(const JobProgress&)>;

  // client_id "" = a unique one from the participant's GUID.
  Client(int domain, const std::string& fastdds_profile, std::string client_id = "", ClientOptions options = {});
  ~Client() override;

  // Sends the task to the least-loaded live daemon (or to any daemon when none is known yet).
  // on_progress (optional) is called from a DDS thread on each progress report.
  Submission submit(const task::Task& task, ProgressCallback on_progress = {});
  // Waits up to timeout, or until no daemon at all has been heard from for daemon_timeout; then
  // the plan has status TIMEOUT and a message saying which, and the request is forgotten.
  // interrupt (optional; a signal handler's flag): once it is set, the job is cancelled and the
  // daemon's answer (CANCELLED, or the plan if it had finished) awaited for up to cancel_wait.
  plan::Plan wait(Submission& submission, std::chrono::milliseconds timeout,
                  const std::atomic<bool>* interrupt = nullptr);
  // Asks the daemon holding the request to cancel it; its reply (CANCELLED, or the plan if it had
  // finished) completes the future. False when this client has no such request pending.
  bool cancel(const std::string& request_id);

  // Daemons heard from within daemon_timeout (heartbeats come every second).
  std::vector<DaemonInfo> daemons() const;
  // Heartbeat writers matched so far (one per running daemon, once discovered): a daemon whose
  // writer matched but whose heartbeat has not arrived yet is not in daemons().
  int daemonWritersMatched() const;
  // Until a daemon that accepts jobs (of this client's model) is heard from, the request topic is
  // matched and so is this client's liveliness writer (or 2 s have passed since the requests
  // matched: a daemon without that topic).
  bool waitForDaemon(std::chrono::milliseconds timeout) const;
  bool anyAcceptingDaemon() const;
  const std::string& clientId() const { return client_id_; }
  // How many times a request was sent again (same daemon or another).
  unsigned long long resends() const;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

 private:
  struct Pending {
    transport::wire::PlanRequest_ request;
    std::promise<plan::Plan> promise;
    ProgressCallback on_progress;
    std::chrono::steady_clock::time_point last_sent, last_heard;
    bool acknowledged = false;  // by its target daemon since it was last sent there
    // Set while a stopping daemon's SHUTTING_DOWN answer waits for another daemon to take the job.
    std::optional<plan::Plan> handed_back;
    std::chrono::steady_clock::time_point handed_back_at;
  };

  void onStatus(eprosima::fastdds::dds::DataReader* reader);
  void onProgress(eprosima::fastdds::dds::DataReader* reader);
  void onResult(eprosima::fastdds::dds::DataReader* reader);
  // The least-loaded accepting daemon of this client's model ("" if none), of those whose request
  // reader has matched and that have not left a request unacknowledged, else of any; caller holds
  // mutex_.
  std::string pickDaemon() const;
  // A word from a daemon about one of our requests: it is not one to avoid. Caller holds mutex_.
  void heardFrom(const std::string& daemon_id, Pending& pending);
  bool alive(const std::string& daemon_id, std::chrono::steady_clock::time_point now) const;
  bool awaitingFailover(const std::string& request_id) const;
  void resendLoop();

  std::unique_ptr<transport::DdsNode> node_;  // destroyed first: no callback outlives the members
  std::string client_id_;
  ClientOptions options_;
  eprosima::fastdds::dds::DataWriter* request_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* cancel_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* liveliness_writer_ = nullptr;  // Channel::kClientLiveliness; nullptr: not granted
  eprosima::fastdds::dds::DataReader* result_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* status_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* progress_reader_ = nullptr;

  mutable std::mutex mutex_;
  std::map<std::string, Pending> pending_;
  std::map<std::string, DaemonInfo> daemons_;
  // Daemon ids that left a request unacknowledged, and since when (forgiven after a while: a real
  // daemon may have been slow once).
  std::map<std::string, std::chrono::steady_clock::time_point> unresponsive_;
  // When each daemon last said a word about one of our requests: one that did recently is slow
  // (a flood), not fake, and its requests are not moved for want of an acknowledgement.
  std::map<std::string, std::chrono::steady_clock::time_point> last_word_;
  RequestReaders request_readers_;
  unsigned long long next_id_ = 1;
  unsigned long long resends_ = 0;
  mutable std::mt19937 rng_;  // tie-breaks between equally loaded daemons (under mutex_)
  bool stopping_ = false;
  std::condition_variable stop_;
  std::thread resender_;

  // A waiter may destroy this Client the moment its answer is set from inside a listener call.
  transport::ListenerGate callbacks_;
};

}  // namespace momentum::client

#pragma once
// The D-VLC agent of one robot (paper, Algorithm 1): perception -> memory ->
// reasoning -> action, single-threaded and event-driven on the injected
// clock. tick() is called at the control rate by whoever runs it (the
// in-process runner or the daemon); it never blocks: reasoner calls are
// asynchronous and the robot keeps moving while they are answered.
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "hal/robot_hal.hpp"
#include "onboard/agent/actuator_health.hpp"
#include "onboard/agent/agent_config.hpp"
#include "onboard/agent/agent_events.hpp"
#include "onboard/agent/decision_cycle_meter.hpp"
#include "onboard/agent/link_loss_estimator.hpp"
#include "onboard/agent/motion_controller.hpp"
#include "onboard/agent/scan_watchdog.hpp"
#include "onboard/agent/task_history.hpp"
#include "onboard/exploration/candidate.hpp"
#include "onboard/mapping/occupancy_mapper.hpp"
#include "onboard/reasoning/reasoner.hpp"
#include "onboard/team/team_link.hpp"

namespace dvlc::onboard {

enum class Phase { WaitMission, Allocating, Running, Done };
enum class Mode { Explore, Execute, Request, Assist, Idle };
const char* to_string(Phase p);
const char* to_string(Mode m);

struct AgentStatus {
  int id = 0;
  Phase phase = Phase::WaitMission;
  Mode mode = Mode::Idle;
  int steps = 0;
  std::optional<hal::Vec2> target;
  hal::Pose pose;
  size_t history = 0;
  uint64_t reasoner_calls = 0;
  double reasoning_time_s = 0;
  std::map<int, double> teammate_age_s;  // time since last message, by teammate
};

using CycleTimes = DecisionCycleSamples;  // decision-cycle compute (for the benchmark and the report)

class Agent {
 public:
  Agent(AgentConfig cfg, hal::RobotHal hal, Reasoner& reasoner, TeamLink& link, AgentEventSink events = {});
  ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  void start_mission(const std::string& instruction);
  void tick();
  // Stops every motion (fault, shutdown, end of mission).
  void halt();

  bool done() const { return phase_ == Phase::Done; }
  // The team link says a teammate is gone (its liveliness lapsed, or it left):
  // presumed lost now rather than after teammate_silence_s of silence. Its
  // claimed goal is ignored and a door job it had accepted is put up again.
  void teammate_lost(int id);
  // Own clock (s) at which this robot took up the mission; nothing before.
  std::optional<double> mission_started_s() const {
    return allocation_started_s_ >= 0 ? std::optional<double>(allocation_started_s_) : std::nullopt;
  }
  int steps() const { return steps_; }
  AgentStatus status() const;
  const GridMap& map() const { return mapper_->grid(); }
  const TaskHistory& history() const { return history_; }
  // A daemon restart (agent_restore.cpp): continue from a saved history, map
  // (fused like a teammate's cells) and step count; false if `cells` does not fit the map.
  bool restore(const TaskHistory& history, const std::vector<Cell>& cells, int steps);
  const AgentConfig& config() const { return cfg_; }
  const CycleTimes& cycle_times() const { return cycle_meter_.times(); }
  const ActuatorHealth& actuator_health() const { return actuator_health_; }
  const ScanWatchdog& scan_watchdog() const { return scan_watchdog_; }
  // Called with each mini-map the exploration decision saw.
  void set_minimap_sink(std::function<void(const hal::Image&, int step)> s) { minimap_sink_ = std::move(s); }
  // The current mini-map, rendered on demand (for status and pictures).
  hal::Image render_minimap() const;

 private:
  struct Teammate {
    hal::Pose pose;
    std::string mode;
    std::optional<hal::Vec2> goal;
    std::vector<Candidate> candidates;
    double heard_s = -1;
    bool lost = false;
    LinkLossEstimator state_link;  // how lossy its state link is: the silence that means lost
  };
  void mark_lost(int id, Teammate& m);
  void publish_map_delta();  // the cells changed since the last one, if any
  struct Snapshot {
    hal::Pose pose;       // at the images' stamp (bearings of what they show)
    hal::Pose scan_pose;  // at the sweep's stamp (where its points are)
    hal::LidarScan scan;
    std::vector<hal::Image> images;
    std::vector<hal::CameraInfo> cameras;
  };
  enum class DoorState { Seen, Requested, Assigned, Opened };
  struct DoorRecord {
    hal::Vec2 position;
    hal::Vec2 approach;  // where a manipulator stands to open it
    DoorState state = DoorState::Seen;
    uint32_t request_id = 0;
    int requester = -1;
    int helper = -1;
    double requested_s = -1;
    int attempts = 0;       // requester: requests after a failed or lost job
    double failed_s = -1e9; // helper: when its own job at this door last failed
  };
  struct AssistJob;
  struct Pending {
    PromptType type = PromptType::Termination;
    std::string purpose = {};
    int camera = -1;
    std::shared_ptr<Snapshot> snap = {};
    std::string object = {};
  };

  // agent.cpp
  double now_s() const;
  void set_mode(Mode m);
  void count_step(const std::string& what);
  void emit(AgentEventKind k, const std::string& detail, hal::Vec2 p = {}, bool room = false);
  void ingest_sensors();
  // A snapshot of the images with the pose and sweep of their capture time.
  std::shared_ptr<Snapshot> snapshot(const std::vector<size_t>& cameras);
  hal::Pose pose_at(hal::Time t) const;
  void receive_messages();
  void handle(const Envelope& e);
  void broadcast_periodic();
  void catch_up_teammate();  // re-sends what a teammate back from lost missed
  void poll_reasoner();
  void on_reply(const Pending& p, const ReasonerReply& r);
  Ticket submit(ReasonerRequest req, Pending p);
  bool in_flight(const std::string& purpose) const;
  void record_discovery(const std::string& target, bool is_room, hal::Vec2 p);
  // Tells the team and the event sink that `target` is at `p` (a new find or a corrected one).
  void announce_discovery(const std::string& target, bool is_room, hal::Vec2 p);
  // agent_allocation.cpp
  void allocation_tick();
  void on_allocation_reply(const Pending& p, const Json& reply);
  // agent_perception.cpp
  void perception_tick();
  void on_verification(const Pending& p, const Json& reply);
  void on_grounding(const Pending& p, const Json& reply);
  void approach_target(const std::string& label, hal::Vec2 target, Mode mode, double standoff);
  void report_object(const std::string& object, hal::Vec2 at, bool needs_operation);
  // agent_room_check.cpp
  void start_room_check(const std::string& type);
  void room_check_scene(const Pending& p, const std::string& statement);
  void on_room_check(const Json& reply);
  bool ruled_out(const std::string& type, int room) const;
  // Where checks of the region `room` as `type` saw too little to tell
  // ("Unknown"), recently: the next check looks from elsewhere.
  std::vector<hal::Vec2> inconclusive_views(const std::string& type, int room) const;
  void on_blocked_door(const Pending& p, const Json& reply);
  void on_summary(const Pending& p, const Json& reply);
  void rooms_tick();
  AreaObservation observe_area(const RoomSegmentation& seg, int room, const std::string& text, hal::Vec2 text_at) const;
  void on_room_classification(const Json& reply);
  void on_place_selection(const Json& reply);
  std::optional<hal::Vec2> entry_point(const RoomRegion& region, CellIndex here,
                                       const std::vector<hal::Vec2>& looked_from = {}) const;
  void termination_tick();
  void on_termination(const Json& reply);
  DoorRecord* find_door(hal::Vec2 p);
  void handle_door_sighting(hal::Vec2 door, const hal::Pose& seen_from);
  // agent_explore.cpp
  void explore_tick();
  std::vector<Candidate> current_candidates();
  void choose_target(std::vector<Candidate> cands);
  void on_exploration(const Json& reply);
  void ask_ahead();
  bool conflicts(hal::Vec2 p) const;
  void go_explore(const Candidate& c);
  void explore_geometric();  // the greedy choice (baseline; model unavailable)
  const Candidate* geometric_best() const;  // of offered_: the highest expected coverage, teammates' goals avoided
  // agent_assist.cpp
  void assist_tick();
  void on_assist_request(int from, const AssistRequestMsg& m);
  void start_job(const DoorRecord& door, uint32_t request_id, int requester);
  // Takes a teammate's request for a door: accept it, then start the job.
  void accept_door_request(DoorRecord& door, uint32_t request_id, int requester, const std::string& capability,
                           hal::Vec2 at);
  void finish_job(bool success);
  // A door was opened: its opening is cleared in the map (the leaf's cells
  // at every level), the LiDAR's gap when there is one, else a disc at `door`.
  void clear_doorway(const std::optional<std::pair<hal::Vec2, hal::Vec2>>& doorway, hal::Vec2 door);
  void on_handle_grounding(const Pending& p, const Json& reply);
  void on_door_check(const Pending& p, const Json& reply);
  void requests_tick();
  // agent_actuators.cpp: actuator faults and LiDAR freshness (issue 9)
  void actuators_tick();
  void on_actuator_fault();
  void on_actuator_recovery();
  bool immobile() const { return actuator_health_.faulted(); }
  bool teammate_can_assist(int id) const;  // alive, and its actuators not faulted
  // agent_pick.cpp: picking objects up, for itself or for a teammate
  void on_pick_request(int from, const AssistRequestMsg& m);
  void request_pick(const std::string& object, hal::Vec2 where);
  void start_pick_job(const std::string& object, hal::Vec2 where, uint32_t request_id, int requester);
  void pick_tick();
  void on_pick_grounding(const Pending& p, const Json& reply);
  void finish_pick(bool success);
  void pick_requests_tick();
  struct PickRequest {
    uint32_t id = 0;
    std::string object;
    hal::Vec2 position;
    double sent_s = 0;
    int attempts = 0;
  };
  std::vector<PickRequest> pick_requests_;

  AgentConfig cfg_;
  hal::RobotHal hal_;
  Reasoner& reasoner_;
  TeamLink& link_;
  AgentEventSink events_;
  std::function<void(const hal::Image&, int)> minimap_sink_;

  std::unique_ptr<OccupancyMapper> mapper_;
  MotionController motion_;
  ActuatorHealth actuator_health_;
  ScanWatchdog scan_watchdog_;
  TaskHistory history_;
  RoomSegmentation rooms_;
  std::map<int, std::string> room_types_;
  RoomClassificationRequest classified_;
  RoomSegmentation classified_rooms_;  // the segmentation those areas came from  // the areas last offered for classification
  std::vector<PlacedDescription> scenes_;
  std::vector<std::string> seen_objects_;  // labels in own recent summaries

  Phase phase_ = Phase::WaitMission;
  Mode mode_ = Mode::Idle;
  std::string mission_;
  std::string task_assign_;
  std::vector<std::string> allocation_chat_;
  int allocation_round_ = 0;
  std::map<int, bool> reviews_;
  double allocation_started_s_ = -1;

  hal::Pose pose_;
  bool have_pose_ = false;
  hal::LidarScan last_scan_;
  std::deque<hal::PoseStamped> pose_history_;  // the last few seconds
  std::deque<hal::LidarScan> scan_history_;    // the last few sweeps
  double faced_s_ = -1;
  double last_scan_insert_s_ = -1e9;
  std::map<int, Teammate> team_;
  std::vector<DoorRecord> doors_;
  std::unique_ptr<AssistJob> job_;
  std::vector<std::pair<hal::Vec2, double>> blacklist_;  // position, until (s)
  // Obstacles felt, not seen (position, until): forgotten after a while, so
  // that a stall against something that moved on does not wall a doorway
  // off for good (no LiDAR sweep clears the levels it marked).
  std::vector<std::pair<hal::Vec2, double>> touch_marks_;
  void mark_contacts();
  std::map<std::pair<long, long>, int> goal_tries_;  // exploration goals ended, by 1 m cell

  std::map<Ticket, Pending> pending_;
  std::optional<Candidate> goal_;
  // A room label is confirmed from inside, on fresh photos, before it is
  // reported; where a check said otherwise, that type is not sought again.
  struct RoomCheck {
    std::string type;
    hal::Vec2 at;
    double since_s = 0;
    bool asked = false;
    RoomClassificationRequest req;
  };
  std::optional<RoomCheck> room_check_;
  struct RuledOut {
    std::string type;
    hal::Vec2 at;
    double until_s;  // a conclusive "not it" lasts; an "Unknown" only a while
  };
  std::vector<RuledOut> not_rooms_;
  std::vector<Candidate> offered_;
  double goal_started_s_ = -1;
  // Look-ahead exploration decision (dvlc): asked for while the robot is
  // still on its way to the current goal, kept until it arrives.
  bool lookahead_asked_ = false;
  std::optional<Json> lookahead_reply_;
  double last_perception_s_ = -1e9, last_rooms_s_ = -1e9, last_state_s_ = -1e9, last_delta_s_ = -1e9, last_summary_s_ = -1e9;
  hal::Vec2 last_summary_at_{};  // where the last scene summary was asked for
  double last_termination_s_ = -1e9, last_candidates_sent_s_ = -1e9, wait_until_s_ = -1;
  size_t found_at_last_termination_ = 0;
  bool no_candidates_ = false;
  double few_cues_since_s_ = -1;  // since when fewer cues than robots were left (-1: enough)
  int steps_ = 0;
  uint32_t next_request_id_ = 1;
  int camera_cursor_ = 0;
  DecisionCycleMeter cycle_meter_;
};

}  // namespace dvlc::onboard

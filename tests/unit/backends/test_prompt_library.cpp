#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "onboard/reasoning/prompt_library.hpp"
#include "tests/unit/backends/backend_test_helpers.hpp"

using namespace dvlc::onboard;
namespace fs = std::filesystem;

TEST(PromptLibrary, LoadsAllElevenPromptsWithDistinctHashes) {
  std::string err;
  auto lib = PromptLibrary::load("prompts", &err);
  ASSERT_TRUE(lib) << err;
  std::set<std::string> hashes;
  for (const auto& p : lib->all()) {
    EXPECT_FALSE(p.text.empty()) << p.file;
    EXPECT_EQ(p.sha256.size(), 64u);
    EXPECT_EQ(p.sha256, sha256_hex(p.text));
    hashes.insert(p.sha256);
  }
  EXPECT_EQ(hashes.size(), 11u);
  EXPECT_EQ(lib->get(PromptType::FollowerReview, true).file, "follower_review_manipulator.txt");
  EXPECT_EQ(lib->get(PromptType::FollowerReview, false).file, "follower_review_uav.txt");
  EXPECT_EQ(lib->get(PromptType::Grounding).file, "single_view_grounding.txt");
}

TEST(PromptLibrary, Sha256KnownVector) {
  EXPECT_EQ(sha256_hex(std::string("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(PromptLibrary, IdentifiesEveryPromptByHashAndByMarker) {
  std::string err;
  auto lib = PromptLibrary::load("prompts", &err);
  ASSERT_TRUE(lib) << err;
  for (const auto& p : lib->all()) {
    auto id = lib->identify(p.text);
    ASSERT_TRUE(id) << p.file;
    EXPECT_TRUE(id->by_hash);
    EXPECT_EQ(id->type, p.type) << p.file;
    EXPECT_EQ(id->manipulator_variant, p.manipulator_variant) << p.file;
    // An edited prompt still names its type on its first line.
    auto edited = lib->identify(p.text + "\nOne more sentence.");
    ASSERT_TRUE(edited) << p.file;
    EXPECT_FALSE(edited->by_hash);
    EXPECT_EQ(edited->type, p.type);
    EXPECT_EQ(edited->manipulator_variant, p.manipulator_variant);
  }
  EXPECT_FALSE(lib->identify("You are a helpful assistant."));
  EXPECT_FALSE(prompt_identity_from_marker("prompt_type: PROMPT_TYPE_NOPE\n"));
  auto cam = prompt_identity_from_marker("\n  prompt_type: PROMPT_TYPE_LOCAL_PLAN_PREDICTION_AA2\nrest");
  ASSERT_TRUE(cam);
  EXPECT_EQ(cam->type, PromptType::Verification);
}

TEST(PromptLibrary, PromptsStateTheirContractFields) {
  std::string err;
  auto lib = PromptLibrary::load("prompts", &err);
  ASSERT_TRUE(lib) << err;
  const std::map<PromptType, std::vector<std::string>> fields = {
      {PromptType::RoomClassification, {"areas", "dimensions", "objects", "results", "description", "areaType"}},
      {PromptType::PlaceSelection, {"overall_task", "explored_rooms", "room_id", "room_description", "detected_objects",
                                    "object_id", "object_description", "action"}},
      {PromptType::LeaderDecomposition, {"my_id", "swarm_situations", "task_assign_chat", "task_assign", "function"}},
      {PromptType::ExplorationSelection, {"candidate_ids", "teammate_ids", "explore_area_id", "overall_task",
                                          "pending_subtasks", "room_descriptions", "candidate_rooms", "yellow cross",
                                          "purple crosses", "blue circles", "red circle", "pink", "white", "black",
                                          "numbered green squares"}},
      {PromptType::Grounding, {"object_need", "action_type", "bounding_box", "x_min", "y_max"}},
      {PromptType::Verification, {"my_id", "overall_task", "key_action_history", "action_robot_id", "statement",
                                  "found", "in_which_photo", "object"}},
      {PromptType::BlockedDoor, {"my_id", "swarm_situations", "need_operate", "operation_robot_id", "bounding_box",
                                 "message", "open_door"}},
      {PromptType::TaskSummary, {"my_id", "key_action_history", "completed", "statement"}},
      {PromptType::Termination, {"my_current_observation", "key_action_history", "task_over", "task_over_reason"}},
  };
  for (const auto& [t, fs] : fields)
    for (const auto& f : fs) EXPECT_NE(lib->get(t).text.find(f), std::string::npos) << lib->get(t).file << ": " << f;
  for (bool m : {false, true})
    for (const char* f : {"task_done", "task_assign_feedback", "task_assign_chat", "swarm_situations"})
      EXPECT_NE(lib->get(PromptType::FollowerReview, m).text.find(f), std::string::npos) << f;
}

TEST(PromptLibrary, MissingFileIsAnErrorNamingIt) {
  const fs::path dir = backend_test::temp_dir("prompts_missing");
  for (const auto& e : fs::directory_iterator("prompts")) fs::copy_file(e.path(), dir / e.path().filename());
  fs::remove(dir / "blocked_door.txt");
  std::string err;
  EXPECT_FALSE(PromptLibrary::load(dir.string(), &err));
  EXPECT_NE(err.find("blocked_door.txt"), std::string::npos) << err;
  EXPECT_NE(err.find("PROMPT_TYPE_LOCAL_PLAN_PREDICTION_B"), std::string::npos) << err;
  fs::remove_all(dir);
}

TEST(PromptLibrary, MissingFolderSaysWhereItLooked) {
  std::string err;
  EXPECT_FALSE(PromptLibrary::load("/nonexistent/dvlc/prompts", &err));
  EXPECT_NE(err.find("/nonexistent/dvlc/prompts"), std::string::npos) << err;
}

TEST(PromptLibrary, EnvironmentVariableComesBeforeTheWorkingDirectory) {
  const fs::path dir = backend_test::temp_dir("prompts_env");
  for (const auto& e : fs::directory_iterator("prompts")) fs::copy_file(e.path(), dir / e.path().filename());
  { std::ofstream(dir / "task_summary.txt", std::ios::app) << "\n(edited copy)\n"; }
  ::setenv("DVLC_PROMPTS", dir.c_str(), 1);
  std::string err;
  auto lib = PromptLibrary::load("", &err);
  ::unsetenv("DVLC_PROMPTS");
  ASSERT_TRUE(lib) << err;
  EXPECT_EQ(lib->dir(), dir.string());
  auto plain = PromptLibrary::load("", &err);
  ASSERT_TRUE(plain) << err;
  EXPECT_NE(lib->get(PromptType::TaskSummary).sha256, plain->get(PromptType::TaskSummary).sha256);
  EXPECT_EQ(lib->get(PromptType::Termination).sha256, plain->get(PromptType::Termination).sha256);
  fs::remove_all(dir);
}

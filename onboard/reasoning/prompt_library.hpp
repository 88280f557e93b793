#pragma once
// The system prompts of prompts/, loaded at run time. One plain-text file per
// prompt type (prompt_file_name(); follower review has a UAV and a
// manipulator template). Each prompt is kept with the SHA-256 of its text so
// that every transcript line says which prompt produced it. Each file starts
// with a marker line "prompt_type: PROMPT_TYPE_..." (plus " variant:
// manipulator" for that template) so that a server can tell the prompt type
// from the system message even when its own prompt folder differs.
//
// Search order for the folder (the first one that exists is used; a file
// missing from it is an error naming the file, never a silent fall-through):
//   1. the explicit directory given to load() (if non-empty),
//   2. $DVLC_PROMPTS,
//   3. ./prompts,
//   4. <exe>/../share/dvlc/prompts (installed layout),
//   5. <exe>/../../prompts (build tree: build/bin/dvlc -> prompts/).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "onboard/reasoning/prompt_type.hpp"

namespace dvlc::onboard {

struct Prompt {
  PromptType type = PromptType::Termination;
  bool manipulator_variant = false;
  std::string file;    // file name inside the folder
  std::string text;
  std::string sha256;  // lowercase hex of the text's bytes
};

// The identity of a system prompt read back from its text.
struct PromptIdentity {
  PromptType type = PromptType::Termination;
  bool manipulator_variant = false;
  bool by_hash = false;  // true: the exact text of this library; false: the marker line
};

class PromptLibrary {
 public:
  static constexpr int kFileCount = kPromptTypeCount + 1;

  // Loads every prompt; on failure `error` says which file and where it looked.
  static std::optional<PromptLibrary> load(const std::string& dir, std::string* error);
  // The folder the search order above selects ("" when none exists).
  static std::string find_dir(const std::string& explicit_dir, std::vector<std::string>* tried = nullptr);

  const Prompt& get(PromptType t, bool manipulator_variant = false) const;
  const std::string& dir() const { return dir_; }
  const std::array<Prompt, kFileCount>& all() const { return prompts_; }
  // The prompt a system message is: exact text (hash) first, then the marker.
  std::optional<PromptIdentity> identify(const std::string& system_text) const;

 private:
  std::string dir_;
  std::array<Prompt, kFileCount> prompts_;
};

// The marker of a prompt text's first lines ("prompt_type: NAME [variant: manipulator]").
std::optional<PromptIdentity> prompt_identity_from_marker(const std::string& text);
std::string sha256_hex(const std::string& bytes);
std::string sha256_hex(const std::vector<uint8_t>& bytes);

}  // namespace dvlc::onboard

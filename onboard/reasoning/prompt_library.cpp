#include "onboard/reasoning/prompt_library.hpp"

#include <openssl/evp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace dvlc::onboard {

namespace {

std::string hex_digest(const void* data, size_t n) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(data, n, md, &len, EVP_sha256(), nullptr);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(len * 2);
  for (unsigned i = 0; i < len; ++i) {
    out.push_back(kHex[md[i] >> 4]);
    out.push_back(kHex[md[i] & 15]);
  }
  return out;
}

bool is_dir(const std::string& p) {
  struct stat st {};
  return !p.empty() && ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string exe_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  std::string p(buf, static_cast<size_t>(n));
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? std::string{} : p.substr(0, slash);
}

// Index in the array: the prompt types in order, the manipulator template last.
size_t slot(PromptType t, bool manipulator) {
  if (t == PromptType::FollowerReview && manipulator) return kPromptTypeCount;
  return static_cast<size_t>(t);
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::string sha256_hex(const std::string& bytes) { return hex_digest(bytes.data(), bytes.size()); }
std::string sha256_hex(const std::vector<uint8_t>& bytes) { return hex_digest(bytes.data(), bytes.size()); }

std::string PromptLibrary::find_dir(const std::string& explicit_dir, std::vector<std::string>* tried) {
  std::vector<std::string> cands;
  if (!explicit_dir.empty()) {
    cands.push_back(explicit_dir);  // an explicit folder is the only one considered
  } else {
    if (const char* env = std::getenv("DVLC_PROMPTS"); env && *env) cands.emplace_back(env);
    cands.emplace_back("./prompts");
    if (const std::string e = exe_dir(); !e.empty()) {
      cands.push_back(e + "/../share/dvlc/prompts");
      cands.push_back(e + "/../../prompts");
    }
  }
  for (const auto& c : cands) {
    if (tried) tried->push_back(c);
    if (is_dir(c)) return c;
  }
  return {};
}

std::optional<PromptLibrary> PromptLibrary::load(const std::string& dir, std::string* error) {
  std::vector<std::string> tried;
  const std::string found = find_dir(dir, &tried);
  auto fail = [&](const std::string& msg) -> std::optional<PromptLibrary> {
    if (error) *error = msg;
    return std::nullopt;
  };
  if (found.empty()) {
    std::string where;
    for (const auto& t : tried) where += (where.empty() ? "" : ", ") + t;
    return fail("no prompts folder found (looked in: " + where +
                "); pass --prompts DIR or set DVLC_PROMPTS");
  }
  PromptLibrary lib;
  lib.dir_ = found;
  for (int i = 0; i < kFileCount; ++i) {
    const bool manip = i == kPromptTypeCount;
    const PromptType t = manip ? PromptType::FollowerReview : static_cast<PromptType>(i);
    Prompt p;
    p.type = t;
    p.manipulator_variant = manip;
    p.file = std::string(prompt_file_name(t, manip));
    const std::string path = found + "/" + p.file;
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail("prompt file missing: " + path + " (prompt type " + std::string(prompt_type_name(t)) + ")");
    std::ostringstream ss;
    ss << in.rdbuf();
    p.text = ss.str();
    if (trim(p.text).empty()) return fail("prompt file is empty: " + path);
    p.sha256 = sha256_hex(p.text);
    lib.prompts_[slot(t, manip)] = std::move(p);
  }
  return lib;
}

const Prompt& PromptLibrary::get(PromptType t, bool manipulator_variant) const {
  return prompts_[slot(t, manipulator_variant)];
}

std::optional<PromptIdentity> prompt_identity_from_marker(const std::string& text) {
  // The marker may be preceded by blank lines; only the first non-blank line counts.
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty()) continue;
    static constexpr std::string_view kKey = "prompt_type:";
    if (line.rfind(kKey, 0) != 0) return std::nullopt;
    std::istringstream words(line.substr(kKey.size()));
    std::string name, key, value;
    words >> name >> key >> value;
    const auto t = prompt_type_from_name(name);
    if (!t) return std::nullopt;
    PromptIdentity id;
    id.type = *t;
    id.manipulator_variant = *t == PromptType::FollowerReview && key == "variant:" && value == "manipulator";
    return id;
  }
  return std::nullopt;
}

std::optional<PromptIdentity> PromptLibrary::identify(const std::string& system_text) const {
  const std::string h = sha256_hex(system_text);
  for (const auto& p : prompts_)
    if (p.sha256 == h) return PromptIdentity{p.type, p.manipulator_variant, true};
  return prompt_identity_from_marker(system_text);
}

}  // namespace dvlc::onboard

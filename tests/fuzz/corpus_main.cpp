// A main() for the fuzz target when it is not linked with libFuzzer: runs
// every file of the given corpus folders, then mutates them (byte flips,
// insertions, deletions, splices, JSON-ish tokens) for --seconds S or
// --runs N, deterministically from --seed.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
uint64_t rng_state = 1;
uint64_t next() {
  uint64_t x = (rng_state += 0x9e3779b97f4a7c15ULL);
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
const char* kTokens[] = {"{", "}", "[", "]", "\"", ":", ",", "null", "true", "false", "-1", "0", "1e309", "-0",
                         "\"bounding_box\"", "\"explore_area_id\"", "\"results\"", "\"found\"", "\"id\"", "\\u0000",
                         "```json\n", "\n```", "99999999999999999999", "[0,0,0,0]", "\"task_over\"", "\xff\xfe"};

std::string mutate(std::string s, const std::vector<std::string>& corpus) {
  const int n = 1 + static_cast<int>(next() % 4);
  for (int i = 0; i < n; ++i) {
    const size_t pos = s.empty() ? 0 : next() % (s.size() + 1);
    switch (next() % 6) {
      case 0: if (!s.empty() && pos < s.size()) s[pos] = static_cast<char>(next()); break;
      case 1: s.insert(pos, 1, static_cast<char>(next())); break;
      case 2: if (pos < s.size()) s.erase(pos, 1 + next() % std::min<size_t>(8, s.size() - pos)); break;
      case 3: s.insert(pos, kTokens[next() % (sizeof kTokens / sizeof *kTokens)]); break;
      case 4: {
        const std::string& o = corpus[next() % corpus.size()];
        if (!o.empty()) s.insert(pos, o.substr(next() % o.size(), 1 + next() % 32));
        break;
      }
      default: if (pos < s.size()) s.resize(pos); break;
    }
  }
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  double seconds = 5;
  long runs = -1;
  std::vector<std::string> corpus;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) { seconds = std::atof(argv[++i]); continue; }
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) { runs = std::atol(argv[++i]); continue; }
    if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) { rng_state = std::strtoull(argv[++i], nullptr, 10); continue; }
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(argv[i])) {
      for (const auto& e : std::filesystem::directory_iterator(argv[i])) files.push_back(e.path());
    } else {
      files.emplace_back(argv[i]);
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::ifstream in(f, std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      corpus.push_back(ss.str());
    }
  }
  if (corpus.empty()) corpus.push_back("{}");
  for (const auto& c : corpus) LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(c.data()), c.size());
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  long done = 0;
  while (runs < 0 ? std::chrono::steady_clock::now() < end : done < runs) {
    const std::string m = mutate(corpus[next() % corpus.size()], corpus);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(m.data()), m.size());
    ++done;
  }
  std::printf("reply_parser_fuzz: %zu corpus inputs, %ld mutations, no crash\n", corpus.size(), done);
  return 0;
}

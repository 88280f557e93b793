#pragma once
// The aggregated table of a bench, in the paper's form plus the extra
// columns: one row per (group, policy). Every figure comes from sim time or
// counters, so the same trials give the same table; wall-clock figures
// (decision-cycle compute, wall time) are kept apart in the timing rows.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dvlc::tools {

// `trials`: report.json records, each with "group" and "lower_bound_s".
// Rows in the order groups and policies first appear.
nlohmann::json aggregate_table(const std::vector<nlohmann::json>& trials);
nlohmann::json aggregate_timing(const std::vector<nlohmann::json>& trials);

std::string format_table_text(const nlohmann::json& table);   // fixed width, for the terminal
std::string format_timing_text(const nlohmann::json& timing);
std::string format_table_csv(const nlohmann::json& table);
std::string format_table_markdown(const nlohmann::json& table, const nlohmann::json& timing);

}  // namespace dvlc::tools

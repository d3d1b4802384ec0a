#include "campaign.hpp"

#include <fmt/core.h>

#include <cstdio>

namespace gridnav::app {

void CampaignFlags::add_to(CLI::App& sub) {
  sub.add_option(
      "--jsonl", jsonl,
      "Write one JSON record an episode (bench scen: a query) to this file (gridnav bench merge reads them)");
  sub.add_option("--shard", shard,
                 "Run only slice I of N of every set of worlds or .scen file (its k-th episode or query is "
                 "shard k mod N + 1's)")
      ->capture_default_str();
  sub.add_flag("--resume", resume,
               "Leave out the episodes the --jsonl file has, and append the others to it");
}

void print_campaign_note(const std::string& note) {
  if (note.empty()) return;
  std::fflush(stdout);
  fmt::print(stderr, "{}\n", note);
}

}  // namespace gridnav::app

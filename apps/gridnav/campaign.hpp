#pragma once
// A suite's campaign flags (--jsonl, --shard, --resume) and the record file they write
// (experiments/campaign_file.hpp; experiments/campaign.hpp merges the records).
#include <CLI/CLI.hpp>

#include <string>

#include "gridnav/experiments/campaign_file.hpp"

namespace gridnav::app {

struct CampaignFlags : experiments::CampaignSettings {
  void add_to(CLI::App& sub);
};

using CampaignOutput = experiments::CampaignFile;

/// A campaign run's note ("the figures above are of this run's ...") on stderr, after the
/// figures on stdout (flushed first, so that a pipe of both keeps the order); none when empty.
void print_campaign_note(const std::string& note);

}  // namespace gridnav::app

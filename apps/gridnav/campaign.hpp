#pragma once
// A suite's campaign flags (--jsonl, --shard, --resume) and the record file they write
// (experiments/campaign_file.hpp; experiments/campaign.hpp merges the records).
#include <CLI/CLI.hpp>

#include "gridnav/experiments/campaign_file.hpp"

namespace gridnav::app {

struct CampaignFlags : experiments::CampaignSettings {
  void add_to(CLI::App& sub);
};

using CampaignOutput = experiments::CampaignFile;

}  // namespace gridnav::app

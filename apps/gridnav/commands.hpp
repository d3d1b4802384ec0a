#pragma once
// Each subcommand registers itself and sets `run` when it is chosen.
#include <CLI/CLI.hpp>
#include <functional>

namespace gridnav::app {

using Action = std::function<int()>;

void add_plan_command(CLI::App& root, Action& run);
void add_bench_command(CLI::App& root, Action& run);
void add_bench_smooth_command(CLI::App& bench, Action& run);
void add_simulate_command(CLI::App& root, Action& run);
void add_render_command(CLI::App& root, Action& run);
void add_paper_command(CLI::App& root, Action& run);
void add_params_command(CLI::App& root, Action& run);
void add_bench_barn_command(CLI::App& bench, Action& run);
void add_bench_mrpb_command(CLI::App& bench, Action& run);
void add_bench_dynamic_command(CLI::App& bench, Action& run);
void add_bench_phases_command(CLI::App& bench, Action& run);
void add_bench_merge_command(CLI::App& bench, Action& run);

}  // namespace gridnav::app

#pragma once
// DIR/report.md (experiment/paper_report.hpp) from the files of the stages
// before it, and DIR/stats/time.json, the seconds of every invocation that
// wrote the report.
#include <chrono>

#include "experiment/paper_context.hpp"
#include "experiment/paper_opponent_chain.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

// `start`: when this invocation began (the report gives its time).
Stage report_stage(const PaperContext& c, const ChainPlan& plan,
                   std::chrono::steady_clock::time_point start);

}  // namespace micro3d

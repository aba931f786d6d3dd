#pragma once
// DIR/report.md (experiment/paper_report.hpp) from the files of the stages
// before it.
#include <chrono>

#include "experiment/paper_context.hpp"
#include "experiment/paper_opponent_chain.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

// `start`: when this invocation began; `earlier_seconds`: the invocations
// before it (StageLog::earlier_seconds): the report gives both times.
Stage report_stage(const PaperContext& c, const ChainPlan& plan,
                   std::chrono::steady_clock::time_point start, double earlier_seconds);

}  // namespace micro3d

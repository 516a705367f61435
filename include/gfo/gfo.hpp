// gfobench in one include: problems, solvers, campaigns, reports, the studio and the command
// line.
// Each part also has its own headers under gfo/<part>/ for a smaller include.
#pragma once

#include <gfo/campaign/campaign_file.hpp>
#include <gfo/campaign/results.hpp>
#include <gfo/campaign/runner.hpp>
#include <gfo/cli/command_line.hpp>
#include <gfo/common/parameters.hpp>
#include <gfo/export/export.hpp>
#include <gfo/problems/problem.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/report/compare.hpp>
#include <gfo/report/html_report.hpp>
#include <gfo/solvers/evaluator.hpp>
#include <gfo/solvers/registry.hpp>
#include <gfo/solvers/solver.hpp>
#include <gfo/studio/server.hpp>

#pragma once

// `quadtune export DIR --format ioh|coco|csv --out OUTDIR`: a campaign's runs in the formats the
// field's tools read (docs/cli.md; docs/reports.md, exports):
//   ioh   IOHexperimenter's Analyzer logger format (v0.3), which IOHanalyzer reads: one folder per
//         optimizer, each with a JSON per problem and a .dat per (problem, dimension);
//   coco  COCO's bbob-new2 format (.info, .dat, .tdat), which cocopp reads: one folder per
//         optimizer, the runs as repeated instances, f_opt the problem's f_ref;
//   csv   one long table, one row per (run, improvement), for IOHanalyzer's custom csv import
//         and any data frame;
//   bbob-biobj  the multi-objective runs (mo:P, zdt1:N) in COCO's bi-objective format, the
//         hypervolume gap to the reference front as the indicator (reports/biobj_export.cpp).
// OUTDIR is built in a hidden folder beside it and renamed into place when complete.

#include <filesystem>
#include <string>
#include <vector>

#include "quadtune/reports/reference_optima.h"

namespace quadtune::reports {

struct ExportOptions {
  std::filesystem::path campaign_dir;
  std::filesystem::path out_dir;
  std::string format;  // "ioh", "coco", "csv" or "bbob-biobj"
};

struct ExportOutcome {
  std::filesystem::path out_dir;
  std::size_t runs = 0;               // records written
  std::size_t files = 0;              // files written
  std::vector<std::string> warnings;  // one line each
};

// The formats, for messages: "ioh, coco, csv, bbob-biobj".
std::string export_format_names();

// Throws std::invalid_argument with one line for bad input: an unknown format, a missing or
// unusable campaign (no records), an OUTDIR that exists and is not an empty folder; and
// std::runtime_error when the file system fails. Nothing is left behind on failure.
ExportOutcome export_campaign(const ExportOptions& options,
                              const ReferenceOptima& optima = ReferenceOptima::builtin());

}  // namespace quadtune::reports

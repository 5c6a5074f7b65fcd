#!/usr/bin/env bash
# Builds quadtune with AddressSanitizer and UndefinedBehaviorSanitizer (QUADTUNE_SANITIZE, at -O1)
# into build-sanitize/ (or $QUADTUNE_BUILD_DIR) and runs the suite under them; any report fails
# a test. Run it before committing a change to the plant, the optimizers or the campaign: it is
# not part of CI, whose two cores would spend about 12 minutes on this build and 5 on these tests
# beside the Release build, the Release suite and the fuzzers (.ci/run; CI stays under 20
# minutes). Extra arguments go to ctest (for example -R Campaign).
#
# Left to the Release suite: the tests that fly quadrotor campaigns or held-out tests at length,
# each minutes instrumented since every quadrotor record carries its held-out test (128 flights,
# 7040 s of flight): the Report and RobustnessReport suites, the MPI campaign, the signal,
# resume and full-disk campaigns, the held-out records, the realism reproducibility and
# derivative-optimizer runs, the single-flight sample comparisons, the exports (their shared
# campaign flies loop:yaw), the lane-sharing quadrotor campaigns, robust:step's optimizer runs
# and its bit-for-bit lanes over 16 variants (over two minutes each instrumented;
# RobustStep.BatchMatchesScalar checks the same lanes on fewer points), and
# GaAndPsoBeatRandomSearchOnStep (a convergence claim over 3000 batched evaluations), the
# multi-objective quadrotor runs, and the generated optimizer table (a sanitized build has no
# Python package, so no python: family to list), and the evaluation memory's quadrotor run and
# held-out test (77 s and 150 s instrumented; they passed under both sanitizers on 2026-12-22, and
# its unit tests stay). Every other
# test runs here, the batch, lane-sharing, one-arithmetic, variant and held-out statistics tests
# among them; the parsers are fuzzed under the same sanitizers (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${QUADTUNE_BUILD_DIR:-build-sanitize}
QUADTUNE_BUILD_DIR="$build_dir" bash scripts/build.sh -DQUADTUNE_SANITIZE=ON \
  -DQUADTUNE_BUILD_BENCHMARKS=OFF
ctest --test-dir "$build_dir" --output-on-failure -j2 "$@" -E "$(tr -d '\n' <<'EXCLUDED'
GaAndPsoBeatRandomSearchOnStep|Mpi\.CampaignOnTwoRanks|Report\.|RobustnessReport\.|
RobustStep\.(CeresAndCeresAutodiffRun|BestFOfARun)|EveryProblem\..*/robust_step|
Guarantees\.(ACampaignStoppedBySigterm|AFullDiskLeavesTheReportFolder|TheReportCountsARepeatedCell)|
Campaign\.(SurvivesSigkillAndResumes|RunCellsStopsWhenPollAsks)|
Cli\.(RealismIsReproducible|TuneOnTheQuadrotorReportsGeneralisation)|
HeldOut\.(InTheTuneRecord|InCampaignRecordsAtAnyThreadCount)|Export\.|
SingleFlight\.(SameSamples|SameRun)|Realism\.DerivativeOptimizersRunUnderRealism|
VariantLanes\.EachLaneIsTheScalarFlight|LaneSharing\.(QuadrotorRecordsAreTheSame|APollThatAsksStopsQuadrotor|EachRecordSaysWhatItsPointsCost)|
RobustStep\.DerivativesAreTheMean|Docs\.TablesAreQuadtuneListMarkdown|MultiObjectiveProblems\.Nsga2BeatsRandomSamplingOnStep|MultiObjectiveCampaign\.|
EvaluationMemory\.(AQuadrotorRunIsTheRunWithoutIt|AHeldOutTestIsRememberedByItsSettingsAndGains)
EXCLUDED
)"

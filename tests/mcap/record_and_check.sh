#!/bin/sh
# Records the indoor mission (simulated time, a hold and a go) and reads the recording back with
# the MCAP project's reader (check_recording.mjs), then checks that the report's account of the
# recording agrees with what was read.
# Usage: record_and_check.sh TAVA WORK_DIR   (run from the repository's root)
set -eu
tava=$1
work=$2
mkdir -p "$work"
if [ ! -d node_modules/@mcap/core ]; then
  echo "record_and_check: node_modules/@mcap/core is missing: run scripts/setup (npm ci)" >&2
  exit 1
fi
"$tava" run --scenario scenarios/indoor-mockup.yaml --task pass-gap --speed 0 --hold 5 --pareto \
  --commands tests/mcap/hold-and-go.yaml --record "$work/indoor.mcap" --out "$work/indoor.json" \
  2>"$work/indoor.log"
node tests/mcap/check_recording.mjs "$work/indoor.mcap" --expect-topic /tf \
  --expect-topic /uav/pose_estimate --expect-topic /telemetry --expect-topic /log \
  --expect-topic /mission/commands --expect-topic /uav/pose --expect-topic /tether \
  --expect-topic /map/scene --expect-topic /plan --expect-topic /plan/report \
  --expect-topic /candidates --expect-topic /candidates/pareto >"$work/read.json"
node -e '
const fs = require("fs");
const report = JSON.parse(fs.readFileSync(process.argv[1])).recording;
const read = JSON.parse(fs.readFileSync(process.argv[2]));
if (!report) throw new Error("the report has no recording");
if (report.error !== "") throw new Error("the recording failed: " + report.error);
if (report.dropped !== 0) throw new Error(report.dropped + " messages dropped");
if (report.messages !== read.messages) {
  throw new Error("the report counts " + report.messages + " messages, the reader " + read.messages);
}
if (report.bytes !== fs.statSync(process.argv[3]).size) throw new Error("bytes differ from the file");
console.log(JSON.stringify(read));
' "$work/indoor.json" "$work/read.json" "$work/indoor.mcap"

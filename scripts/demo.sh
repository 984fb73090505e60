#!/usr/bin/env bash
# The README's first command: builds aipc and runs the whole pipeline on a shipped procedure, the
# replacement of a failed board in a powered rack (examples/replace-pcb.aip). It is planned once,
# agent-independently, then translated and generated for two agents: the VAL II program of the
# PUMA-560 and the English procedure of a novice crewmember are printed; the simulator page (to
# open in a browser), the JSON document and the Graphviz graphs are written to build/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DAIP_BUILD_TESTS=OFF -DAIP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build -j"$(nproc)"
aipc=build/tools/aipc/aipc
out=build/demo
mkdir -p "$out"
job=(-I . compile examples/replace-pcb.aip --problem replace-board-7)

echo "== VAL II program for the PUMA-560 (aipc compile --agent puma-560 --target val2)"
"$aipc" "${job[@]}" --agent puma-560 --target val2
echo
echo "== English procedure for a novice crewmember (aipc compile --agent crew-novice --target english)"
"$aipc" "${job[@]}" --agent crew-novice --target english
"$aipc" -o "$out/replace-board-7.html" "${job[@]}" --agent puma-560 --target sim
"$aipc" -o "$out/replace-board-7.json" "${job[@]}" --agent puma-560 --target json
"$aipc" -o "$out/replace-board-7.dot" "${job[@]}" --agent dual-arm-robot --target dot
echo
echo "== Written to $out/"
echo "  replace-board-7.html           the simulator page: the PUMA-560 doing the plan; open it in a browser"
echo "  replace-board-7.commands.json  the command stream the page plays, for other simulators"
echo "  replace-board-7.json           both plans, bindings and traces (schema: docs/schema/plan.schema.json)"
echo "  replace-board-7.dot            the temporal network and the two-armed robot's schedule (dot -Tsvg)"

#!/bin/sh
# The layering check fails on a planted back door: a copy of the tree's layer table over a
# small tree in which the model includes a protocol header, and the learner a rig header.
set -eu
check=$1 layers=$2
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
for unit in $(sed -e 's/#.*//' -e 's/:.*//' "$layers"); do mkdir -p "$tree/$unit"; done
printf '#include "model/own.h"\n#include <vector>\n' > "$tree/model/clean.h"
printf '#include "model/robot_model.h"\n' > "$tree/vision/allowed.h"
printf '#include "model/robot_model.h"\n#include "tools/protocols/hebbian_report.h"\n' > "$tree/model/back_door.h"
printf '#include "rig/rig.h"\n' > "$tree/learner/back_door.cc"
if out=$(/usr/bin/python3 "$check" "$tree" --layers "$layers" 2>/dev/null); then
  echo "the planted back doors passed"; exit 1
fi
echo "$out"
echo "$out" | grep -q 'model/back_door.h:2: includes "tools/protocols/hebbian_report.h": model may not include tools/protocols' || { echo "the model's back door was not named"; exit 1; }
echo "$out" | grep -q 'learner/back_door.cc:1: includes "rig/rig.h": learner may not include rig' || { echo "the learner's back door was not named"; exit 1; }
[ "$(echo "$out" | wc -l)" -eq 2 ] || { echo "expected exactly the two planted offences"; exit 1; }
# A table whose arrows run both ways is refused.
printf 'model: sim\nsim: model\n' > "$tree/loop.txt"
mkdir -p "$tree/x" && cd "$tree"
if /usr/bin/python3 "$check" "$tree" --layers "$tree/loop.txt" >/dev/null 2>&1; then echo "a cycle passed"; exit 1; fi
echo "back doors and a cycle refused"

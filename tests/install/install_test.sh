#!/usr/bin/env bash
# Installs the build tree into a scratch prefix and uses it as a lab would, with no
# source tree in sight: builds the FK example and the example plugin out of tree against
# the installed package, runs the example, and lists the plugins with the installed
# program. Usage: install_test.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
build_dir="$1"
scratch="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$scratch"
mkdir -p "$scratch"
prefix="$scratch/prefix"

cmake --install "$build_dir" --prefix "$prefix" > "$scratch/install.log"
for f in bin/eyehand lib/cmake/eyehand/eyehandConfig.cmake lib/cmake/eyehand/eyehandConfigVersion.cmake \
         include/eyehand/model/kinematics.h include/eyehand/rig/plugin_api.h share/eyehand/assets/rigs/sim.yaml \
         share/eyehand/serve/index.html share/eyehand/serve/viewer.js; do
  [[ -e "$prefix/$f" ]] || { echo "not installed: $f"; exit 1; }
done
# The shared libraries carry SONAMEs with the version.
readelf -d "$prefix/lib/libeyehand_model.so" | grep -q 'SONAME.*libeyehand_model.so.0.1' \
  || { echo "libeyehand_model.so has no versioned SONAME"; exit 1; }

for project in fk_program example_plugin buggy_plugin sim_program; do
  cmake -S "$here/$project" -B "$scratch/$project" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$prefix" > "$scratch/$project.configure.log" \
    || { cat "$scratch/$project.configure.log"; exit 1; }
  cmake --build "$scratch/$project" > "$scratch/$project.build.log" || { cat "$scratch/$project.build.log"; exit 1; }
done
grep "INTERFACE_LINK_LIBRARIES" "$scratch/fk_program.configure.log"

"$scratch/fk_program/fk_example" "$here/fk_program/planar_arm.urdf" "$prefix/share/eyehand/assets/urdf/eyehand_rig.urdf"

# The simulated rig, driven by a program that links the exported eyehand::sim_backend.
"$scratch/sim_program/sim_example" "$prefix/share/eyehand/assets/rigs/sim.yaml"

# The installed program finds its own plugins (bin/../lib) and the out-of-tree one.
out="$("$prefix/bin/eyehand" backends --plugin-path "$scratch/example_plugin")"
echo "$out"
grep -Eq '^  example_hold  ok  ' <<<"$out" || { echo "example plugin not loaded"; exit 1; }
grep -Eq '^  loaded_mock  ok  ' <<<"$out" || { echo "installed mock plugin not found beside the program"; exit 1; }
# The installed contract kit, run as a vendor runs it on their out-of-tree plugin.
cat > "$scratch/example_rig.yaml" <<EOF
name: example
plugin_path: ["$scratch/example_plugin"]
components:
  arm: {backend: example_hold, joints: [joint_a, joint_b]}
EOF
"$prefix/bin/eyehand" contract --rig "$scratch/example_rig.yaml" --no-camera || { echo "the example plugin fails the contract"; exit 1; }
# Each planted bug is caught by the installed kit, by the check that should catch it (the
# mock head gives the rig a simulated clock: the timing checks need no real time).
while read -r bug check extra; do
  cat > "$scratch/buggy_rig.yaml" <<EOF
name: buggy
plugin_path: ["$scratch/buggy_plugin"]
model: "$prefix/share/eyehand/assets/urdf/eyehand_rig.urdf"
backends:
  buggy: {step_deadline: 0.1, read_deadline: 0.1}
components:
  arm: {backend: buggy, bug: $bug$extra}
  head: {backend: mock}
EOF
  if report="$("$prefix/bin/eyehand" contract --rig "$scratch/buggy_rig.yaml" --no-camera --group arm)"; then
    echo "$report"; echo "planted bug $bug passed the installed contract kit"; exit 1
  fi
  grep -q "^FAIL  $check: " <<<"$report" || { echo "$report"; echo "planted bug $bug not caught by the $check check"; exit 1; }
done <<'EOF'
limits_beyond_urdf spec , allow_wider_limits: true
limits_in_degrees spec , allow_wider_limits: true
latency_stamped_now follows
duplicate_new_sequence fresh_samples
hanging_read read
throwing_read read
hanging_step lifecycle
nan_position read
wrong_size read
ignores_commands follows
wrong_direction follows
jump_on_activate activation
sequence_never_advances read
EOF
echo "the installed contract kit caught all 13 planted bugs"
# Moved elsewhere, the tree still works (relative RPATH), and the program reads the
# installed assets, not the source tree's: a link renamed in the installed URDF shows.
mv "$prefix" "$scratch/moved"
sed -i 's/"pedestal"/"pedestal_installed"/g' "$scratch/moved/share/eyehand/assets/urdf/eyehand_rig.urdf"
"$scratch/moved/bin/eyehand" info --json > "$scratch/info.json"
grep -q '"pedestal_installed"' "$scratch/info.json" || { echo "the installed program did not read its installed assets"; exit 1; }
# The moved tree's image codecs module (LIBDIR/eyehand, loaded on first use) writes its frames.
LD_DEBUG=files "$scratch/moved/bin/eyehand" dump --frames 1 --out "$scratch/dump" 2> "$scratch/dump_loader.log" > /dev/null ||
  { tail -20 "$scratch/dump_loader.log"; echo "the moved program cannot dump"; exit 1; }
grep -q "file=$scratch/moved/lib[^ ]*/eyehand/libeyehand_image_codecs.so" "$scratch/dump_loader.log" ||
  { grep "image_codecs" "$scratch/dump_loader.log"; echo "the image codecs module was not loaded from the moved tree"; exit 1; }
test -s "$scratch/dump/left/000000.png" || { echo "the moved program wrote no frame"; exit 1; }
echo "install test passed"

#!/usr/bin/env bash
# Builds the Debian package (cpack -G DEB), checks its Depends name the Debian packages
# the program links and opens, unpacks it into a scratch root (dpkg -x) and runs the
# program from there: the RPATH ($ORIGIN/../lib) finds the unpacked libraries, not the
# build tree's. Usage: deb_test.sh BUILD_DIR SCRATCH_DIR VERSION
set -euo pipefail
build_dir="$1"
scratch="$2"
version="$3"
rm -rf "$scratch"
mkdir -p "$scratch"
(cd "$build_dir" && cpack -G DEB -B "$scratch/package" > "$scratch/cpack.log") || { cat "$scratch/cpack.log"; exit 1; }
deb="$(ls "$scratch"/package/eyehand_*.deb)"
dev="$(ls "$scratch"/package/eyehand-dev_*.deb)"
# The runtime package holds no headers, archives or CMake files; the -dev one holds them
# and depends on exactly this runtime.
# (Listed once into a variable: grep -q stopping early would kill dpkg-deb with SIGPIPE.)
runtime_files="$(dpkg-deb -c "$deb")"
dev_files="$(dpkg-deb -c "$dev")"
if grep -E '/include/|\.a$|/cmake/|\.o$' <<<"$runtime_files"; then echo "the runtime package holds development files"; exit 1; fi
for f in include/eyehand/rig/rig.h lib/cmake/eyehand/eyehandConfig.cmake libeyehand_rig_api.a; do
  grep -q "$f" <<<"$dev_files" || { echo "eyehand-dev lacks $f"; exit 1; }
done
dev_depends="$(dpkg-deb -f "$dev" Depends)"
grep -q "eyehand (= $version)" <<<"$dev_depends" || { echo "eyehand-dev Depends '$dev_depends' lacks eyehand (= $version)"; exit 1; }
depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
for needed in libbullet libopencv-core libyaml-cpp libassimp liburdfdom-model libegl1 libegl-mesa0 libgl1-mesa-dri; do
  grep -q "$needed" <<<"$depends" || { echo "Depends lacks $needed"; exit 1; }
done

root="$scratch/root"
dpkg -x "$deb" "$root"
got="$(env -u LD_LIBRARY_PATH "$root/usr/bin/eyehand" --version)"
[[ "$got" == "$version" ]] || { echo "eyehand --version printed '$got', expected '$version'"; exit 1; }
# Every eyehand library the program loads comes from the unpacked root.
if ldd "$root/usr/bin/eyehand" | grep libeyehand_ | grep -v "=> $root/usr/"; then
  echo "libraries resolved outside the unpacked package"; exit 1
fi
# The Python module is unpacked beside the package and finds the same libraries.
if [[ -d "$root/usr/lib/python3/dist-packages" ]]; then
  py="$(env -u LD_LIBRARY_PATH PYTHONPATH="$root/usr/lib/python3/dist-packages" /usr/bin/python3 -c 'import eyehand; print(eyehand.__version__)')"
  [[ "$py" == "$version" ]] || { echo "the unpacked Python module reports '$py'"; exit 1; }
fi
echo "deb test passed: $(basename "$deb"), $(basename "$dev")"

#!/usr/bin/env bash
# Builds the Debian package and checks that it works from the installed layout alone:
# build (the two executables) -> cpack -G DEB -> dpkg-deb -I/-c -> dpkg -x into a scratch root -> run the CLI and
# a GUI screenshot from there. Not run by CI (it takes minutes). Usage: packaging/check-deb.sh [BUILD_DIR]
# (default build/; a build directory configured here for the first time gets tests and benchmarks switched off).
#
# The executables look for models in $INFOSEARCH_RESOURCE_DIR, then in the source tree they were built from, then
# in <exe dir>/../share/infosearch-studio/models. To be sure the installed copy is the one used, the runs happen
# in a private mount namespace (unshare) with an empty tmpfs over the source tree's resources/, and once more
# with the installed models removed, which must fail naming the installed path.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$root/build}")
jobs=${JOBS:-2}

step() { echo "check-deb: $*"; }
fail() { echo "check-deb: FAILED: $*" >&2; exit 1; }

command -v dpkg-shlibdeps >/dev/null || fail "dpkg-shlibdeps missing (packaging/install-deps.sh installs dpkg-dev)"

step "configure $build"
if [ -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
else
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DINFOSEARCH_BUILD_BENCHMARKS=OFF >/dev/null
fi
step "build infosearch infosearch-cli (-j$jobs)"
cmake --build "$build" -j "$jobs" --target infosearch infosearch-cli

step "cpack -G DEB"
rm -f "$build"/infosearch-studio_*.deb
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls "$build"/infosearch-studio_*.deb)
step "package: $deb"
dpkg-deb -I "$deb"
listing=$(dpkg-deb -c "$deb")
echo "$listing"

for f in ./usr/bin/infosearch ./usr/bin/infosearch-cli \
         ./usr/share/infosearch-studio/models/reacher2.xml ./usr/share/infosearch-studio/models/reacher_parts/arm2.xml \
         ./usr/share/applications/infosearch-studio.desktop \
         ./usr/share/icons/hicolor/scalable/apps/infosearch-studio.svg \
         ./usr/share/metainfo/infosearch-studio.metainfo.xml \
         ./usr/share/doc/infosearch-studio/LICENSE ./usr/share/doc/infosearch-studio/README.md; do
  grep -qE " $f\$" <<<"$listing" || fail "$f is not in the package"
done
grep -q "smoke" <<<"$listing" && fail "test-only smoke models are in the package"
depends=$(dpkg-deb -f "$deb" Depends)
for p in libegl1 libegl-mesa0 libosmesa6 libgl1-mesa-dri libmujoco libqt6widgets6; do
  grep -q "$p" <<<"$depends" || fail "Depends lacks $p: $depends"
done
[ "$(dpkg-deb -f "$deb" Package)" = "infosearch-studio" ] || fail "package name"

if command -v appstreamcli >/dev/null; then
  step "appstreamcli validate (errors fail; warnings are reported)"
  out=$(appstreamcli validate --no-net "$root/packaging/infosearch-studio.metainfo.xml" || true)
  echo "$out"
  grep -q '^E:' <<<"$out" && fail "metainfo has errors"
fi
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$root/packaging/infosearch-studio.desktop" || fail "desktop entry"
fi

scratch=$(mktemp -d /tmp/infosearch-deb.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
pkgroot="$scratch/root"
step "extract into $pkgroot"
dpkg -x "$deb" "$pkgroot"

# The run-time checks, executed inside the namespace (or directly if unshare is unavailable).
cat >"$scratch/run.sh" <<'INNER'
set -euo pipefail
pkgroot=$1 scratch=$2 resources=$3 isolated=$4
if [ "$isolated" = 1 ]; then mount -t tmpfs none "$resources"; fi
unset INFOSEARCH_RESOURCE_DIR
bin=$pkgroot/usr/bin
echo "check-deb: infosearch-cli envs"
"$bin/infosearch-cli" envs
echo "check-deb: infosearch-cli train (short)"
"$bin/infosearch-cli" train --env reacher2 --resolution 10 --trials 5 --out "$scratch/cli-session"
test -s "$scratch/cli-session/trials.jsonl"
echo "check-deb: infosearch --new-default ... --screenshot"
QT_QPA_PLATFORM=offscreen "$bin/infosearch" --new-default "$scratch/gui-session" --screenshot "$scratch/gui.png"
test "$(head -c 8 "$scratch/gui.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a
echo "check-deb: screenshot $(stat -c %s "$scratch/gui.png") bytes"
if [ "$isolated" = 1 ]; then
  echo "check-deb: without the installed models the run must fail, naming the installed path"
  models=$pkgroot/usr/share/infosearch-studio/models
  mv "$models" "$models.away"
  if msg=$("$bin/infosearch-cli" train --env reacher2 --resolution 10 --trials 2 --out "$scratch/none" 2>&1); then
    echo "check-deb: the run succeeded without the installed models: it found them elsewhere" >&2; exit 1
  fi
  mv "$models.away" "$models"
  echo "  $msg"
  grep -q "share/infosearch-studio/models" <<<"$msg" || { echo "check-deb: the error names another path" >&2; exit 1; }
fi
INNER

if unshare -rm true 2>/dev/null; then
  step "runs in a mount namespace with $root/resources hidden"
  unshare -rm bash "$scratch/run.sh" "$pkgroot" "$scratch" "$root/resources" 1 || fail "installed-layout run"
else
  step "WARNING: unshare unavailable: the runs may find models in the source tree"
  bash "$scratch/run.sh" "$pkgroot" "$scratch" "$root/resources" 0 || fail "installed-layout run"
fi
step "OK: $deb"

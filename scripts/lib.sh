# Shared steps of scripts/run, scripts/test and scripts/bench: install what is missing, build.
# Sourced, not run.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export NODE_PATH=/usr/share/nodejs  # Emscripten's JS optimiser needs Debian's acorn
JOBS="${JOBS:-2}"

# Each step says how long the script has run and the processor time (user + sys) its finished
# steps took, so a slow phase shows in CI's output, and a loaded machine (wall time far above
# processor time / cores) shows too. The processor time is this shell's: a step run in the
# background counts once it has been waited for.
CLK_TCK="$(getconf CLK_TCK)"
log() {
  local stat cpu=0
  local -a fields
  # /proc/<this shell>/stat after the command's name holds fields 3 onwards: cutime and cstime
  # (16, 17) are its waited-for children's user and sys time, in clock ticks.
  if read -r stat 2>/dev/null < "/proc/$BASHPID/stat"; then
    read -ra fields <<< "${stat##*) }"
    cpu=$(( (fields[13] + fields[14]) / CLK_TCK ))
  fi
  printf '\033[1m==> [%dm%02ds, cpu %dm%02ds] %s\033[0m\n' $((SECONDS / 60)) $((SECONDS % 60)) \
    $((cpu / 60)) $((cpu % 60)) "$*"
}

as_root() {
  if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
    echo "need root to install Debian packages: $*" >&2; return 1; fi
}

# Debian packages the build and the tests need, each checked by a file it installs.
install_packages() {
  local want=(
    "emscripten:/usr/bin/emcc"
    "cmake:/usr/bin/cmake"
    "g++:/usr/bin/g++"
    "make:/usr/bin/make"
    "libeigen3-dev:/usr/include/eigen3/Eigen/Core"
    "libglm-dev:/usr/include/glm/glm.hpp"
    "nlohmann-json3-dev:/usr/include/nlohmann/json.hpp"
    "libgtest-dev:/usr/include/gtest/gtest.h"
    "libvalijson-dev:/usr/include/valijson/validator.hpp"
    "nodejs:/usr/bin/node"
    "npm:/usr/bin/npm"
    "chromium:/usr/bin/chromium"
    "gzip:/bin/gzip"
  )
  local missing=()
  for pair in "${want[@]}"; do
    [ -e "${pair#*:}" ] || missing+=("${pair%%:*}")
  done
  # npm may come with node from elsewhere; only ask Debian for it when there is no npm at all.
  if command -v npm >/dev/null; then missing=("${missing[@]/npm}"); fi
  if command -v node >/dev/null; then missing=("${missing[@]/nodejs}"); fi
  local list=()
  for m in "${missing[@]}"; do [ -n "$m" ] && list+=("$m"); done
  if [ ${#list[@]} -gt 0 ]; then
    log "installing Debian packages: ${list[*]}"
    as_root apt-get update -qq
    # Without recommends: on a fresh Debian 12 this list pulls in about 940 packages with them,
    # about 700 without (Debian's npm alone brings some 350, valijson some 100).
    DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${list[@]}"
  fi
  check_node
}

# The node layers and playwright-core 1.61 need node 18 or newer. Debian 12's nodejs is 18.20;
# a newer node already on the PATH is used as it is.
check_node() {
  local major
  major="$(node -p 'process.versions.node.split(".")[0]')"
  if [ "$major" -lt 18 ]; then
    echo "node $(node --version) at $(command -v node) is too old: the tests need node 18 or newer" >&2
    return 1
  fi
}

install_npm() {
  cd "$ROOT"
  if [ ! -d node_modules/playwright-core ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    log "installing npm packages"
    npm ci --no-audit --no-fund --loglevel=error
  fi
  vendor_libraries
}

# The export encoders, served from public/vendor/ (not committed) so the app needs no network:
# each package's own browser build, copied as it is (docs/dependencies.md says why each).
vendor_libraries() {
  mkdir -p "$ROOT/public/vendor"
  cp "$ROOT/node_modules/fflate/esm/browser.js" "$ROOT/public/vendor/fflate.js"
  cp "$ROOT/node_modules/gifenc/dist/gifenc.esm.js" "$ROOT/public/vendor/gifenc.js"
  cp "$ROOT/node_modules/mediabunny/dist/bundles/mediabunny.min.mjs" "$ROOT/public/vendor/mediabunny.js"
}

build_native() {
  log "building native (build/native)"
  cmake -S "$ROOT" -B "$ROOT/build/native" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$ROOT/build/native" -j"$JOBS" "$@"
}

build_wasm() {
  log "building wasm (build/wasm)"
  if [ ! -f "$ROOT/build/wasm/CMakeCache.txt" ]; then
    # emcmake's default emulator passes a flag node 20 rejects: name node itself.
    emcmake cmake -S "$ROOT" -B "$ROOT/build/wasm" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CROSSCOMPILING_EMULATOR=/usr/bin/node >/dev/null
  else
    # Configured again each time, as natively: a new native_tests/<module> folder is found by a
    # glob that only configuring reads (the cache keeps Emscripten's toolchain).
    cmake -S "$ROOT" -B "$ROOT/build/wasm" >/dev/null
  fi
  cmake --build "$ROOT/build/wasm" -j"$JOBS" "$@"
}

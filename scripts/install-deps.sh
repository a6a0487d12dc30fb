#!/usr/bin/env bash
# Installs Repose's build dependencies from Debian 12 packages, and with
#   --test      what the test suite needs beyond them (Slurm and munge, whose daemons the Slurm
#               test starts on localhost: a quickstart does not need them);
#   --sanitize  clang, its sanitizer runtimes, LLVM's OpenMP runtime with its TSan tool (Archer)
#               and llvm-symbolizer, for scripts/sanitize.sh;
#   --tidy      clang-tidy, for scripts/tidy.sh;
#   --browser   Chromium, for scripts/check_report.sh (the report rendered headless).
# Idempotent: packages already present are skipped; works as root or through sudo.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config
  libopencv-dev libpng-dev libjpeg62-turbo-dev libeigen3-dev libgsl-dev libosmesa6-dev
  nlohmann-json3-dev doctest-dev libcli11-dev libassimp-dev
  libbenchmark-dev gnuplot-nox
)
for flag in "$@"; do
  case "$flag" in
    --test) packages+=(slurm-wlm munge) ;;
    --sanitize) packages+=(clang libclang-rt-dev libomp-dev llvm) ;;
    --tidy) packages+=(clang-tidy) ;;
    --browser) packages+=(chromium) ;;
    *)
      echo "install-deps: error: unknown option $flag (known: --test, --sanitize, --tidy, --browser)" >&2
      exit 2
      ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo_cmd=()
elif command -v sudo >/dev/null 2>&1; then
  sudo_cmd=(sudo)
else
  echo "install-deps: error: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs (Debian, as root) what building and testing eomgen needs, only where it is missing
# (clang and libclang-rt-14-dev: the libFuzzer target in fuzz/; texlive-latex-base: pdflatex and amsmath
# for tests/linearize/latex.sh and tests/latex; poppler-utils: pdftotext, pdftoppm for tests/latex and
# scripts/latex-page.sh; parallel: scripts/eomsim-sweep), and what eomsim --html and its
# browser test need (chromium here, the npm packages of web/ by scripts/install-web.sh), and the
# Cortex-M4F tests of tests/cross (gcc-arm-none-eabi, libnewlib-arm-none-eabi for its C library
# and semihosting, qemu-system-arm for the mps2-an386 board: 26 packages, 880 MiB; docs/embedded.md).
set -eu
packages="cmake make g++ gcc pkg-config libginac-dev libcln-dev libeigen3-dev gnuplot-nox binutils lld util-linux clang libclang-rt-14-dev texlive-latex-base poppler-utils parallel bc"
packages="$packages chromium"
packages="$packages gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: missing Debian packages:$missing (run as root, or apt-get install them)" >&2
    exit 1
  fi
  echo "install-deps: installing$missing"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi
bash "$(dirname "$0")/install-web.sh"

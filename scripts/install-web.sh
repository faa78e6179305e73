#!/usr/bin/env bash
# Installs what eomsim --html and its browser test need (called by scripts/install-deps.sh):
# Node.js and npm (the machine's, else Debian's nodejs and npm), then web/'s npm packages at the
# versions of web/package-lock.json (three.js, esbuild, playwright-core, pngjs) with `npm ci`,
# only when web/node_modules does not already hold exactly them. Debian's chromium, which the
# test drives, is in install-deps.sh's package list.
set -eu
cd "$(dirname "$0")/../web"
if ! command -v npm >/dev/null 2>&1; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-web: npm is missing (run as root, or apt-get install nodejs npm)" >&2
    exit 1
  fi
  echo "install-web: installing nodejs npm"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
# node_modules/.eomgen-lock: the package-lock.json that the last `npm ci` here installed.
if ! cmp -s package-lock.json node_modules/.eomgen-lock; then
  echo "install-web: npm ci in web/"
  npm ci --no-audit --no-fund --loglevel=error
  cp package-lock.json node_modules/.eomgen-lock
fi

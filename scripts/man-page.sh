#!/usr/bin/env bash
# Writes aquasim's man page (section 1) from the program's own help, with
# help2man: the top-level --help and --version, then a section per command
# from `aquasim help CMD` (its description, usage and options), so the page
# says what --help says and nothing else.
#   scripts/man-page.sh PROGRAM OUT.1
set -euo pipefail
[[ $# -eq 2 ]] || { echo "usage: $0 PROGRAM OUT.1" >&2; exit 2; }
program=$1
out=$2
command -v help2man >/dev/null || { echo "$0: help2man is not installed (Debian: help2man)" >&2; exit 1; }
include=$(mktemp)
trap 'rm -f "$include" "$out.tmp"' EXIT
# The commands, as the top-level help lists them.
commands=$("$program" --help | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}')
[[ -n $commands ]] || { echo "$0: $program --help lists no commands" >&2; exit 1; }
{
  echo "[COMMANDS]"
  for command in $commands; do
    echo ".SS \"aquasim $command\""
    echo ".nf"
    # Backslashes and leading dots or quotes would be read as roff.
    "$program" help "$command" | sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"
    echo ".fi"
  done
  echo "[SEE ALSO]"
  echo "The documents in /usr/share/doc/aquasim (README.md, docs/*.md) and"
  echo ".BR aquasim-analysis (1)."
} > "$include"
help2man --no-info --section 1 --name "batch experiment runner for the Aquarobot thesis's models" \
  --include "$include" --output "$out.tmp" "$program"
mv "$out.tmp" "$out"

#!/usr/bin/env bash
# Writes the real output of every command the docs show into the docs.
#
#   bash scripts/gen-docs.sh            # README.md and docs/*.md, in place
#   bash scripts/gen-docs.sh docs/map.md  # one page
#
# A page marks a command with a line of its own,
#
#   <!-- run: stickslip classify --v 1 --mu 0.3 -->
#
# and this script puts the command's output in a ```text block right below
# it (replacing the block that is there): the line `$ COMMAND`, its stdout,
# its stderr without the progress lines (those redrawn with a carriage
# return), and `[exit N]` when it does not exit 0. `<!-- check: ... -->`
# works the same, and tests/cli/docs.rs runs those commands again and
# compares their output with the page's block: keep them cheap (well under
# a second), plain (`stickslip` and its arguments, no pipes or quotes) and
# free of timings. A `run` command is shell text: it may pipe into `head`,
# or read a file an earlier command of the same page wrote (each page runs
# in a fresh temp folder of its own, `stickslip` on the PATH).
#
# Uses target/release/stickslip (built first; STICKSLIP overrides it). Every
# command of the docs is quick: the whole script takes well under a minute
# on 2 cores. Run it whenever a command's output changes, and look at the
# diff before committing it.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD

if [ -z "${STICKSLIP:-}" ]; then
    cargo build --release --bin stickslip
    STICKSLIP=$repo/target/release/stickslip
fi
[ -x "$STICKSLIP" ] || { echo "gen-docs: no binary at $STICKSLIP" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/bin"
ln -s "$STICKSLIP" "$tmp/bin/stickslip"

if [ $# -gt 0 ]; then
    pages=("$@")
else
    pages=(README.md docs/*.md)
fi

# Drops the progress lines from stderr: a line with a carriage return keeps
# what comes before the first one, and goes when nothing does.
strip_progress() {
    awk '{ n = index($0, "\r"); if (n) { $0 = substr($0, 1, n - 1); if ($0 == "") next } print }'
}

# The block for one command, run in folder $2.
block() {
    local cmd=$1 dir=$2 rc=0
    (cd "$dir" && PATH="$tmp/bin:$PATH" timeout 120 bash -c "$cmd" \
        </dev/null >"$tmp/out" 2>"$tmp/err") || rc=$?
    echo '```text'
    echo "\$ $cmd"
    sed -e '$a\' "$tmp/out" # a last line without its newline gets one
    strip_progress <"$tmp/err"
    [ "$rc" = 0 ] || echo "[exit $rc]"
    echo '```'
}

marker='^<!-- (run|check): (.*) -->$'
status=0
for page in "${pages[@]}"; do
    work=$(mktemp -d -p "$tmp")
    new="$tmp/page.md"
    : >"$new"
    skip=0 # 1: after a marker, 2: inside the old block being replaced
    count=0
    start=$SECONDS
    while IFS= read -r line || [ -n "$line" ]; do
        if [ "$skip" = 2 ]; then
            [ "$line" = '```' ] && skip=0
            continue
        fi
        if [ "$skip" = 1 ]; then
            skip=0
            if [ "$line" = '```text' ]; then
                skip=2
                continue
            fi
        fi
        printf '%s\n' "$line" >>"$new"
        if [[ $line =~ $marker ]]; then
            block "${BASH_REMATCH[2]}" "$work" >>"$new"
            count=$((count + 1))
            skip=1
        fi
    done <"$page"
    if [ "$skip" = 2 ]; then
        echo "gen-docs: $page: a block after a marker is never closed" >&2
        status=1
        continue
    fi
    if cmp -s "$new" "$page"; then
        echo "gen-docs: $page: $count commands, unchanged ($((SECONDS - start)) s)"
    else
        cp "$new" "$page"
        echo "gen-docs: $page: $count commands, rewritten ($((SECONDS - start)) s)"
    fi
done
exit $status

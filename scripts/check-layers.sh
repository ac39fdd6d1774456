#!/usr/bin/env bash
# Checks the module layering of src/ (no dependencies beyond bash and awk):
#
# 1. Each top-level module imports only modules below it in LAYERS (low to
#    high); a top-level module missing from LAYERS fails too.
# 2. No import cycle between the parts of src/analysis (its folders and
#    top-level files), nor between the top-level modules.
#
# Imports are the paths `crate::...` and `super::...` anywhere in the code
# (use lines and inline paths; comments are skipped). Inside src/analysis a
# name taken from the facade (`crate::analysis::classify`) counts as an
# import of the part that src/analysis/mod.rs re-exports it from.
# Prints every wrong edge with the file it is in; exits 1 if there is one.
# With --graph it also lists every edge found (part: from -> to).
set -euo pipefail
cd "$(dirname "$0")/.."

LAYERS="units table model sim plot theme analysis figures scene render app cli"

# The top-level modules and the parts of src/analysis, from the tree.
tops=$(find src -mindepth 1 -maxdepth 1 \( -type d -o -name '*.rs' \) -printf '%f\n' |
    sed 's/\.rs$//' | grep -vx 'lib\|main' | sort -u | tr '\n' ' ')
parts=$(find src/analysis -mindepth 1 -maxdepth 1 \( -type d -o -name '*.rs' \) -printf '%f\n' |
    sed 's/\.rs$//' | grep -vx 'mod' | sort -u | tr '\n' ' ')

read -r -d '' AWK <<'EOF' || true
function add_edge(kind, from, to, file) {
    if (from == to || to == "") return
    if ((kind, from, to) in seen) return
    seen[kind, from, to] = file
    adj[kind, from] = adj[kind, from] " " to
    nodes[kind, from] = 1
    nodes[kind, to] = 1
}

# One import path (segments in p[1..n]) found in the current file.
function resolve(p, n,    a, m, k, i, node) {
    m = 0
    if (p[1] == "crate") {
        for (i = 2; i <= n; i++) a[++m] = p[i]
    } else {
        k = 0
        while (k < n && p[k + 1] == "super") k++
        for (i = 1; i <= depth - k; i++) a[++m] = cur[i]
        for (i = k + 1; i <= n; i++) a[++m] = p[i]
    }
    if (m == 0) return
    if (!(a[1] in is_top)) {
        unknown[a[1]] = FILENAME
        return
    }
    add_edge("top", cur[1], a[1], FILENAME)
    # Inside analysis, between its parts (analysis/mod.rs is the facade).
    if (cur[1] == "analysis" && a[1] == "analysis" && filedepth >= 2 && m >= 2) {
        node = a[2]
        if (!(node in is_part)) node = (node in facade) ? facade[node] : ""
        add_edge("analysis", cur[2], node, FILENAME)
    }
}

# Parses every `crate::` / `super::` path in `t` (a line or a whole use
# statement), groups `{a, b::c}` one level deep.
function scan(t,    i, s, before, rest, n, p, seg, grp, depthb, j, c, item, q, w) {
    while (match(t, /(crate|super)::/)) {
        i = RSTART
        before = (i > 1) ? substr(t, i - 1, 1) : " "
        rest = substr(t, i)
        t = substr(t, i + RLENGTH)
        if (before ~ /[A-Za-z0-9_:$]/) continue
        n = 0
        while (match(rest, /^[A-Za-z_][A-Za-z0-9_]*/)) {
            p[++n] = substr(rest, 1, RLENGTH)
            rest = substr(rest, RLENGTH + 1)
            if (substr(rest, 1, 2) != "::") break
            rest = substr(rest, 3)
        }
        if (substr(rest, 1, 1) == "{") {
            depthb = 0
            item = ""
            for (j = 1; j <= length(rest); j++) {
                c = substr(rest, j, 1)
                if (c == "{") { depthb++; if (depthb == 1) continue }
                if (c == "}") depthb--
                if (depthb == 0 || (depthb == 1 && c == ",")) {
                    gsub(/^[ \t\n]+/, "", item)
                    if (match(item, /^[A-Za-z_][A-Za-z0-9_]*/)) {
                        w = substr(item, 1, RLENGTH)
                        for (q = 1; q <= n; q++) g[q] = p[q]
                        if (w != "self") g[n + 1] = w
                        resolve(g, (w != "self") ? n + 1 : n)
                    }
                    item = ""
                    if (depthb == 0) break
                    continue
                }
                item = item c
            }
        } else if (n > 0) {
            resolve(p, n)
        }
    }
}

function strip_comment(line,    i, pre, quotes) {
    if (line ~ /^[ \t]*\/\//) return ""
    i = index(line, "//")
    if (i == 0) return line
    pre = substr(line, 1, i - 1)
    quotes = gsub(/"/, "\"", pre)
    return (quotes % 2 == 0) ? pre : line
}

BEGIN {
    n = split(layers, l, " ")
    for (i = 1; i <= n; i++) pos[l[i]] = i
    n = split(tops, l, " ")
    for (i = 1; i <= n; i++) is_top[l[i]] = 1
    n = split(parts, l, " ")
    for (i = 1; i <= n; i++) is_part[l[i]] = 1
}

# The facade comes first: `pub use PART::{names}` in src/analysis/mod.rs.
FNR == 1 { fileno++ }

fileno == 1 {
    stmt = stmt " " $0
    if (index($0, ";") == 0) next
    if (match(stmt, /pub use [a-z_0-9]+::/)) {
        part = substr(stmt, RSTART + 8, RLENGTH - 10)
        names = substr(stmt, RSTART + RLENGTH)
        gsub(/[{};]/, " ", names)
        gsub(/[a-z_0-9]+::/, "", names)
        k = split(names, l, /[ ,]+/)
        for (i = 1; i <= k; i++) if (l[i] != "") facade[l[i]] = part
    }
    stmt = ""
    next
}

FNR == 1 {
    path = FILENAME
    sub(/^src\//, "", path)
    sub(/\.rs$/, "", path)
    split("", cur)
    filedepth = split(path, cur, "/")
    if (cur[filedepth] == "mod") delete cur[filedepth--]
    depth = filedepth
    inline = 0
    stmt = ""
}

{
    if ($0 ~ /^(pub(\([a-z]+\))? )?mod [A-Za-z_0-9]+ \{/) { inline = 1; cur[++depth] = "(inline)" }
    else if ($0 ~ /^}/ && inline) { inline = 0; delete cur[depth--] }
    line = strip_comment($0)
    if (stmt != "" || (line ~ /(^|[^A-Za-z0-9_])use / && index(line, ";") == 0)) {
        stmt = stmt " " line
        if (index(line, ";") == 0) next
        line = stmt
        stmt = ""
    }
    scan(line)
}

function dfs(kind, u,    list, k, i, v, j, from) {
    color[kind, u] = 1
    stack[++sp] = u
    k = split(adj[kind, u], list, " ")
    for (i = 1; i <= k; i++) {
        v = list[i]
        if (color[kind, v] == 0) {
            dfs(kind, v)
        } else if (color[kind, v] == 1) {
            printf "import cycle in %s:\n", kind
            for (j = sp; stack[j] != v; j--) ;
            for (; j <= sp; j++) {
                from = stack[j]
                to = (j < sp) ? stack[j + 1] : v
                printf "    %s -> %s (in %s)\n", from, to, seen[kind, from, to]
            }
            bad = 1
        }
    }
    color[kind, u] = 2
    sp--
}

END {
    if (graph) for (e in seen) {
        split(e, f, SUBSEP)
        printf "%s: %s -> %s\n", f[1], f[2], f[3] | "sort"
    }
    if (graph) close("sort")
    for (m in is_top) if (!(m in pos)) {
        printf "module %s is not in LAYERS of scripts/check-layers.sh\n", m
        bad = 1
    }
    for (m in unknown) {
        printf "import of crate::%s (in %s): no such top-level module\n", m, unknown[m]
        bad = 1
    }
    for (e in seen) {
        split(e, f, SUBSEP)
        if (f[1] == "top" && (f[2] in pos) && (f[3] in pos) && pos[f[3]] > pos[f[2]]) {
            printf "layer violation: %s imports %s (a higher layer) in %s\n", f[2], f[3], seen[e]
            bad = 1
        }
    }
    for (e in nodes) {
        split(e, f, SUBSEP)
        if (color[f[1], f[2]] == 0) { sp = 0; dfs(f[1], f[2]) }
    }
    exit bad
}
EOF

files=$(find src -name '*.rs' ! -path src/lib.rs ! -path src/main.rs | sort)
graph=0
[ "${1:-}" = --graph ] && graph=1
if awk -v graph="$graph" -v layers="$LAYERS" -v tops="$tops" -v parts="$parts" "$AWK" \
    src/analysis/mod.rs $files; then
    echo "layers: ok ($LAYERS)"
else
    echo "layers: wrong edges above (order, low to high: $LAYERS)"
    exit 1
fi

#!/usr/bin/env bash
# t01-symbols: the symbols the tree's libraries define, read with nm.
#   - every global symbol of a library carries that library's prefix;
#   - no symbol is defined in two libraries;
#   - the Abaqus object and libppcz_uel.so export exactly the element's entry
#     points: uel_, ppcz_uel_last_error, ppcz_uel_clear_error and whatever
#     docs/uel.md lists under "Exported symbols".
# The make rule installs a copy into $(BUILD)/tests/tree/ with the build and
# source folders filled in, so scripts/run-tests runs it without arguments;
# a first argument overrides the build folder, a second the source folder.
set -u
build=${1:-@BUILD@}
srcdir=${2:-@SRCDIR@}
lib=$build/lib
passed=0; failed=0
shown=40 # offending symbols printed a check; the rest are counted

pass() { passed=$((passed + 1)); echo "ok   $1"; }
fail() { # name, what was found (one item a line)
    failed=$((failed + 1))
    local items=$2
    local count; count=$(printf '%s\n' "$items" | grep -c .)
    echo "FAIL $1: $count found"
    printf '%s\n' "$items" | head -n "$shown" | sed 's/^/       /'
    [ "$count" -gt "$shown" ] && echo "       ... and $((count - shown)) more"
    return 0
}

# Global defined symbols of an archive or object, "object symbol" a line.
# nm -g --defined-only lists T D B R (and C V W G S U/u/i if present).
globals() {
    nm -A -g --defined-only "$1" 2>/dev/null |
        awk '{ n = split($1, where, ":"); obj = where[n - 1]
               if (NF >= 3) print obj, $NF }' | sort -u
}

# --- a. each library's prefix --------------------------------------------
# library, the pattern a symbol must match, a pattern it must not match.
# A named OpenMP critical section, #pragma omp critical(name), is the global
# .gomp_critical_user_name: its name must carry the prefix too.  AddressSanitizer
# (ASAN=1) adds __odr_asan.NAME beside each global variable NAME: NAME is checked.
check_prefix() {
    local name=$1 allowed=$2 refused=$3 file=$lib/$1
    if [ ! -f "$file" ]; then
        fail "$name: prefix" "$file: not built"; return
    fi
    local syms; syms=$(globals "$file")
    if [ -z "$syms" ]; then
        fail "$name: prefix" "nm lists no global symbol in $file"; return
    fi
    local bad
    bad=$(printf '%s\n' "$syms" |
          awk -v ok="$allowed" -v no="$refused" '{ name = $2; sub(/^\.gomp_critical_user_/, "", name); sub(/^__odr_asan\./, "", name) }
              !(name ~ ok) || (no != "" && name ~ no) { print $2 "  (" $1 ")" }')
    if [ -z "$bad" ]; then
        pass "$name: every global symbol ($(printf '%s\n' "$syms" | wc -l)) matches $allowed${refused:+, none $refused}"
    else
        fail "$name: global symbols without the prefix $allowed${refused:+ (or with $refused)}" "$bad"
    fi
}
check_prefix libppcz_uel.a    '^(uel_|ppcz_uel_)' ''
check_prefix libppcz_common.a '^ppcz_'           ''
check_prefix libppcz_driver.a '^ppcz_'           '^(ppcz_prep_|ppcz_post_|ppcz_uel_)'
check_prefix libppcz_prep.a   '^ppcz_prep_'      ''
check_prefix libppcz_post.a   '^ppcz_post_'      ''

# --- b. nothing defined in two libraries ----------------------------------
dup=$(for a in libppcz_uel.a libppcz_common.a libppcz_driver.a libppcz_prep.a libppcz_post.a; do
          [ -f "$lib/$a" ] && globals "$lib/$a" | awk -v l="$a" '{ print $2, l }'
      done | sort -u |
      awk '{ libs[$1] = libs[$1] " " $2; n[$1]++ }
           END { for (s in n) if (n[s] > 1) print s ":" libs[s] }' | sort)
if [ -z "$dup" ]; then
    pass "no symbol is defined in two libraries"
else
    fail "symbols defined in two libraries" "$dup"
fi

# --- c. what the element exports into a host process ----------------------
# The entry points: the three every host needs, and the table of docs/uel.md's
# "Exported symbols" section (first column, in backquotes).
documented=$(awk '/^## /{ inside = ($0 ~ /^## Exported symbols/) }
                  inside && /^\| *`[A-Za-z_][A-Za-z0-9_]*` *\|/ {
                      s = $0; sub(/^\| *`/, "", s); sub(/`.*/, "", s); print s }' \
             "$srcdir/docs/uel.md" 2>/dev/null)
expected=$(printf '%s\n' uel_ ppcz_uel_last_error ppcz_uel_clear_error $documented | sort -u)

check_exports() { # label, file, nm options
    local label=$1 file=$2; shift 2
    if [ ! -f "$file" ]; then
        fail "$label: exports" "$file: not built"; return
    fi
    local got; got=$(nm "$@" "$file" 2>/dev/null | awk 'NF >= 3 { print $NF }' | sort -u)
    local extra missing
    extra=$(comm -13 <(printf '%s\n' "$expected") <(printf '%s\n' "$got") | grep .)
    missing=$(comm -23 <(printf '%s\n' "$expected") <(printf '%s\n' "$got") | grep .)
    if [ -z "$extra" ] && [ -z "$missing" ]; then
        pass "$label exports exactly: $(printf '%s\n' "$got" | paste -sd " ")"
    else
        fail "$label exports other than the entry points" \
             "$({ [ -n "$extra" ] && printf '%s\n' "$extra" | sed 's/$/  (exported, not an entry point)/'
                 [ -n "$missing" ] && printf '%s\n' "$missing" | sed 's/$/  (entry point not exported)/'; })"
    fi
}
check_exports "ppcz_uel_abaqus.o (nm -g --defined-only)" "$lib/ppcz_uel_abaqus.o" -g --defined-only
check_exports "libppcz_uel.so (nm -D --defined-only)" "$lib/libppcz_uel.so" -D --defined-only

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]

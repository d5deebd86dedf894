#!/usr/bin/env bash
# t02-includes: the include structure of the tree's own headers and sources
# (tests/tree/include_graph.py): no include cycle, and private headers
# included only where they may be.  Installed into $(BUILD)/tests/tree/ with
# the source folder filled in; a first argument overrides it.
srcdir=${1:-@SRCDIR@}
exec /usr/bin/python3 "$srcdir/tests/tree/include_graph.py" "$srcdir"

#!/bin/sh
# Stands in for the check suites when configure found no check library:
# reports them skipped (exit 77) instead of leaving them out unseen.
echo "SKIP: the check library (>= 0.10) was not found by configure (or --without-check);" \
	"no unit or X suite was built or run"
exit 77

#!/bin/sh
# Fails (status 1) when valgrind reported an error in any of the logs named,
# and prints them; quiet and status 0 otherwise.  make check-valgrind runs
# cglab with --log-file=valgrind-check.%p.log, one log a process, and
# memcheck follows each process cglab forks until it execs: a -j job, and a
# sandbox's child before it starts bwrap.  valgrind's --error-exitcode sets
# only the status of a process that exits under it, so an error in a child
# that then execs (its status is the new program's) is found in its log
# alone.  Under --quiet a log holds only what valgrind reports: an error
# (or a definite leak) is a heading "==PID== What" with its stack below;
# valgrind's own notes are "--PID--" lines or "==PID== Warning: ...", and
# "Process terminating with default action of signal" is how a process
# ended, not an error.  (A nonzero ERROR SUMMARY, which valgrind prints
# without --quiet, counts too; the logs of a run without --quiet are not
# read by these rules otherwise.)
# Usage: tools/valgrind-errors.sh LOG...
found=0
for log in "$@"; do
	[ -f "$log" ] || continue
	if awk '
		/ERROR SUMMARY: [1-9]/ { bad = 1 }
		/^==[0-9]+== [^ ]/ && !/^==[0-9]+== ([Ww]arning: |WARNING: |Process terminating with default action)/ { bad = 1 }
		END { exit !bad }' "$log"; then
		echo "valgrind reported an error in $log:"
		cat "$log"
		found=1
	fi
done
exit "$found"

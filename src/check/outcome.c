#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>

#include "check/outcome.h"

void run_outcome(RunResult *r, int status, bool killed, bool unsafe)
{
	if (killed)
		r->timed_out = !r->returned;
	int sig = 0;
	if (WIFSIGNALED(status))
		sig = WTERMSIG(status);
	else if (WIFEXITED(status) && !unsafe && WEXITSTATUS(status) > 128)
		sig = WEXITSTATUS(status) - 128;
	else if (WIFEXITED(status))
		r->exit_status = WEXITSTATUS(status);
	if (sig == SIGXCPU)
		r->timed_out = r->cpu_limit = true;
	else if (sig && sig != SIGKILL)
		r->signal = sig;
	else if (sig == SIGKILL && !r->timed_out && !r->truncated && !r->garbled)
		r->signal = sig;
}

static const char *signal_name(int sig)
{
	switch (sig) {
	case SIGSEGV: return "SIGSEGV";
	case SIGBUS: return "SIGBUS";
	case SIGFPE: return "SIGFPE";
	case SIGILL: return "SIGILL";
	case SIGABRT: return "SIGABRT";
	case SIGKILL: return "SIGKILL";
	case SIGXFSZ: return "SIGXFSZ, a file over the size limit";
	default: return "a signal";
	}
}

/* A SIGSEGV with a putpixel this near the stack's limit is the stack's overflow. */
enum { STACK_SLACK = 512 << 10 };

void run_failure(const CheckKind *kind, const RunResult *r, char *what, size_t len)
{
	what[0] = 0;
	if (r->timed_out) {
		if (r->cpu_limit)
			snprintf(what, len, "no result after %d s of CPU time (SIGXCPU)", RUN_CPU_S);
		else
			snprintf(what, len, "no result after %d s", RUN_TIMEOUT_S);
	} else if (r->garbled) {
		snprintf(what, len, "your program wrote on cglab's record channel (fd 3) itself");
	} else if (r->signal == SIGSEGV && r->depth >= RUN_STACK_BYTES - STACK_SLACK) {
		/* The deepest putpixel was within STACK_SLACK of the limit: the stack ran out. */
		int n = snprintf(what, len, "your recursion overflowed the %d MiB stack (SIGSEGV) at "
		                 "step %zu, %.1f MiB deep", RUN_STACK_BYTES >> 20, r->n,
		                 (double)r->depth / (1 << 20));
		if (r->frame > 0 && n > 0 && (size_t)n < len)
			snprintf(what + n, len - (size_t)n, ", %ld calls of %ld bytes", r->depth / r->frame,
			         r->frame);
	} else if (r->signal) {
		snprintf(what, len, "your program crashed (%s)", signal_name(r->signal));
		if (kind->plots)
			snprintf(what + strlen(what), len - strlen(what), " at step %zu", r->n);
	} else if (!r->returned && !r->truncated) {
		snprintf(what, len, "your program exited (status %d)", r->exit_status);
		if (kind->plots)
			snprintf(what + strlen(what), len - strlen(what), " at step %zu", r->n);
	}
}

/*
 * The files tempfiles.h removes when a signal ends the program.
 *
 * A signal handler can only reach file-scope state, so the list is one: a
 * fixed table (no allocation in the handler), each slot a path and a flag.
 * The handler calls only unlink, sigaction and raise, which are
 * async-signal-safe.
 */

#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "app/tempfiles.h"

static const int fatal_signals[] = {SIGTERM, SIGINT, SIGHUP};
enum { NSIGNALS = sizeof fatal_signals / sizeof fatal_signals[0] };

static struct {
	volatile sig_atomic_t used;
	char path[PATH_MAX];
} tracked[TEMPFILES_MAX];

static bool handlers_installed;

static void remove_tracked(int sig)
{
	for (int i = 0; i < TEMPFILES_MAX; i++)
		if (tracked[i].used)
			(void)unlink(tracked[i].path);
	struct sigaction dfl;
	memset(&dfl, 0, sizeof dfl);
	dfl.sa_handler = SIG_DFL;
	sigemptyset(&dfl.sa_mask);
	(void)sigaction(sig, &dfl, NULL);
	(void)raise(sig); /* delivered once the handler returns: the signal unblocks */
}

static void install_handlers(void)
{
	for (int i = 0; i < NSIGNALS; i++) {
		struct sigaction old, sa;
		if (sigaction(fatal_signals[i], NULL, &old) != 0 || old.sa_handler != SIG_DFL)
			continue; /* ignored, or someone else's to handle */
		memset(&sa, 0, sizeof sa);
		sa.sa_handler = remove_tracked;
		sigemptyset(&sa.sa_mask);
		for (int k = 0; k < NSIGNALS; k++)
			sigaddset(&sa.sa_mask, fatal_signals[k]);
		(void)sigaction(fatal_signals[i], &sa, NULL);
	}
	handlers_installed = true;
}

void tempfiles_block(sigset_t *old)
{
	sigset_t set;
	sigemptyset(&set);
	for (int i = 0; i < NSIGNALS; i++)
		sigaddset(&set, fatal_signals[i]);
	pthread_sigmask(SIG_BLOCK, &set, old);
}

void tempfiles_unblock(const sigset_t *old)
{
	pthread_sigmask(SIG_SETMASK, old, NULL);
}

int tempfiles_track(const char *path)
{
	if (strlen(path) >= PATH_MAX)
		return -1;
	sigset_t old;
	tempfiles_block(&old);
	if (!handlers_installed)
		install_handlers();
	int slot = -1;
	for (int i = 0; i < TEMPFILES_MAX && slot < 0; i++)
		if (!tracked[i].used)
			slot = i;
	if (slot >= 0) {
		strcpy(tracked[slot].path, path);
		tracked[slot].used = 1;
	}
	tempfiles_unblock(&old);
	return slot;
}

void tempfiles_forget(int handle)
{
	if (handle < 0 || handle >= TEMPFILES_MAX)
		return;
	sigset_t old;
	tempfiles_block(&old);
	tracked[handle].used = 0;
	tempfiles_unblock(&old);
}

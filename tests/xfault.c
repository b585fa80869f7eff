/*
 * A test-only LD_PRELOAD library that plants faults in cglab from outside,
 * so that the program itself carries no test hooks and no test-only build.
 * It interposes two Xlib calls and acts on CGLAB_FAULT, a comma-separated
 * list of:
 *
 *   shm-refuse      XShmAttach names a segment id that does not exist, so
 *                   the X server really refuses the attach with an error,
 *                   as it does for a client in another IPC namespace.
 *   stop-in-attach  the process stops itself (SIGSTOP) just before sending
 *                   XShmAttach: the moment a hung server or a SIGKILL would
 *                   catch it, made deterministic.
 *   invalid-read    XOpenDisplay first reads past a heap block: memcheck
 *                   must report it and make the run fail.
 *
 * Without CGLAB_FAULT every call goes straight to the real function.
 */

#define _GNU_SOURCE /* RTLD_NEXT */
#include <dlfcn.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <X11/Xlib.h>
#include <X11/extensions/XShm.h>

#include "plantlist.h"

/* Prototypes for the interposed functions (-Wmissing-prototypes). */
Display *XOpenDisplay(_Xconst char *name);
Bool XShmAttach(Display *dpy, XShmSegmentInfo *seg);


static void *real(const char *name)
{
	void *f = dlsym(RTLD_NEXT, name);
	if (!f) {
		fprintf(stderr, "xfault: no %s to interpose\n", name);
		abort();
	}
	return f;
}

Display *XOpenDisplay(_Xconst char *name)
{
	if (planted("invalid-read")) {
		char *block = calloc(16, 1);
		volatile size_t past = 16; /* opaque to the compiler's bounds checks */
		if (block && block[past] == 42) /* one byte past the block: memcheck reports it */
			fputs("xfault: unlikely\n", stderr);
		free(block);
	}
	Display *(*open)(_Xconst char *) = (Display * (*)(_Xconst char *)) real("XOpenDisplay");
	return open(name);
}

Bool XShmAttach(Display *dpy, XShmSegmentInfo *seg)
{
	Bool (*attach)(Display *, XShmSegmentInfo *) =
		(Bool(*)(Display *, XShmSegmentInfo *))real("XShmAttach");
	if (planted("stop-in-attach"))
		raise(SIGSTOP);
	if (!planted("shm-refuse"))
		return attach(dpy, seg);
	XShmSegmentInfo bogus = *seg;
	bogus.shmid = -1; /* no such segment: the server's shmat fails */
	Bool ok = attach(dpy, &bogus);
	seg->shmseg = bogus.shmseg;
	return ok;
}

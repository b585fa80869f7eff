/*
 * dos.h: sleep on delay, the speaker as the terminal's bell, and the date
 * and time of the graphics library's clock (vclock_realtime).
 */

#include <stdbool.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

#include "graphics/dos.h"
#include "graphics/vclock.h"

unsigned int cglab_sleep(unsigned int seconds)
{
	/* In steps of at most a thousand seconds, so that the milliseconds fit an unsigned. */
	while (seconds > 0) {
		unsigned step = seconds > 1000 ? 1000 : seconds;
		delay(step * 1000u);
		seconds -= step;
	}
	return 0;
}

/* The speaker is on: between sound() and nosound(). */
static bool sounding;

/*
 * The PC speaker's tone, which plays until nosound, is one terminal bell
 * when it starts: a sound() while the speaker is already on (a siren's
 * rising pitch) rings nothing more, and nosound() lets the next sound()
 * ring again (each note of a melody).  Only a terminal's standard error
 * hears it.
 */
void sound(unsigned frequency)
{
	(void)frequency;
	if (!sounding && isatty(STDERR_FILENO)) {
		fputc('\a', stderr);
		fflush(stderr);
	}
	sounding = true;
}

void nosound(void)
{
	sounding = false;
}

static struct tm local_now(long *nanoseconds)
{
	struct timespec ts;
	vclock_realtime(&ts);
	time_t t = ts.tv_sec;
	struct tm tm;
	localtime_r(&t, &tm);
	if (nanoseconds)
		*nanoseconds = ts.tv_nsec;
	return tm;
}

void gettime(struct time *timep)
{
	long ns;
	struct tm tm = local_now(&ns);
	timep->ti_hour = (unsigned char)tm.tm_hour;
	timep->ti_min = (unsigned char)tm.tm_min;
	timep->ti_sec = (unsigned char)(tm.tm_sec > 59 ? 59 : tm.tm_sec);
	timep->ti_hund = (unsigned char)(ns / 10000000L);
}

void cglab_getdate(struct date *datep)
{
	struct tm tm = local_now(NULL);
	datep->da_year = tm.tm_year + 1900;
	datep->da_mon = (char)(tm.tm_mon + 1);
	datep->da_day = (char)tm.tm_mday;
}

/* The time from dos.h: gettime and getdate around a delay and a sleep. */
#include <dos.h>
#include <graphics.h>
#include <stdio.h>

int main(void)
{
	struct time t0, t1;
	struct date d;
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "");
	gettime(&t0);
	delay(1500);
	sleep(2);
	gettime(&t1);
	getdate(&d);
	sound(440);
	nosound();
	printf("%d:%d:%d.%d %d:%d:%d.%d %d-%d-%d\n", t0.ti_hour, t0.ti_min, t0.ti_sec, t0.ti_hund,
	       t1.ti_hour, t1.ti_min, t1.ti_sec, t1.ti_hund, d.da_year, d.da_mon, d.da_day);
	closegraph();
	return 0;
}

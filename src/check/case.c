/*
 * A case's arguments for driver.c (kinds.h's case_arg, case_arg_str and
 * case_call), apart from the frontend so that the kinds link without it
 * (fuzz/fuzz_check.c).
 */

#include <stdio.h>

#include "check/kinds.h"

void case_arg_str(CheckCase *c, const char *s)
{
	if (c->argc >= CASE_ARGS)
		return;
	snprintf(c->store[c->argc], CASE_ARG_LEN, "%s", s);
	c->argv[c->argc + 1] = c->store[c->argc];
	c->argc++;
	c->argv[c->argc + 1] = NULL;
}

void case_arg(CheckCase *c, long v)
{
	char buf[CASE_ARG_LEN];
	snprintf(buf, sizeof buf, "%ld", v);
	case_arg_str(c, buf);
}

void case_call(CheckCase *c, const char *call, const int *v, int n)
{
	case_arg_str(c, call);
	for (int i = 0; i < n; i++)
		case_arg(c, v[i]);
}

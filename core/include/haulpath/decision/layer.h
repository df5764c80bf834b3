// The client's decision: a turntable as an investment, per dump and for the
// site (cash flow, net present value, rate of return, payback).
#pragma once

#include "haulpath/decision/capital_case.h"
#include "haulpath/decision/cash_flow.h"

// The client's decision: a turntable as an investment, per dump and for the site (cash flow,
// net present value, rate of return, payback), what it hangs on, the reversing and the ground it frees.
#pragma once

#include "haulpath/decision/capital_case.h"
#include "haulpath/decision/capital_sensitivity.h"
#include "haulpath/decision/cash_flow.h"
#include "haulpath/decision/decision.h"
#include "haulpath/decision/ground_freed.h"
#include "haulpath/decision/reversing_exposure.h"

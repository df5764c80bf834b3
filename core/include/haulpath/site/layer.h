// The site around the paths: barriers and the boundary, the truck's body, and
// how close the body comes to them along a path, exactly, and the region it sweeps.
#pragma once

#include "haulpath/site/barrier.h"
#include "haulpath/site/body.h"
#include "haulpath/site/clearance.h"
#include "haulpath/site/envelope.h"

// The site around the paths: barriers and the boundary, the truck's body, and
// how close the body comes to them along a path, exactly.
#pragma once

#include "haulpath/site/barrier.h"
#include "haulpath/site/body.h"
#include "haulpath/site/clearance.h"

// Files: the project file (reader and writer), atomic writes, site images' sizes
// and paths, and world files.
#pragma once

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/image_path.h"
#include "haulpath/io/image_size.h"
#include "haulpath/io/project_file.h"
#include "haulpath/io/world_file.h"

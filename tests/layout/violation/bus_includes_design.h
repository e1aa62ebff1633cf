// SPDX-License-Identifier: GPL-3.0-or-later
// Not compiled: the layout check reads this file as if it were in core/bus, and must refuse it
// because dextra::bus does not link dextra::design (the bus knows servo steps, not the design).
#pragma once

#include "dextra/design/design.h"

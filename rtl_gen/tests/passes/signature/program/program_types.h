/* Includes the header declaring the signature's type. */
#pragma once
#include "point.h"

b 2;
#include "a"

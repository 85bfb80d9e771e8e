// Two multiplies, one add and one divide of doubles.
double fp(double a, double b, double c) { return (a * b + c * c) / (a - 0.5); }

"""Table 2 of the paper (Algorithms performances on the robotic manipulators of Table 1),
as printed: per case the precision, count, indeterminate and time of the cusp and of the
node algorithm ("improved" = the node time with the Ibex contractors of Sect. 5.3.1).
Intel Core i7, 64-bit OS. The two f rows differ in precision."""

# case: (cusp precision, cusps, indeterminate, time,
#        node precision, nodes, indeterminate, time, improved time)
TABLE2 = {
    "a": ("1e-4", "4", "no", "32 s", "2.5e-10", "0", "no", "10 h", "23 min"),
    "b": ("1e-4", "4", "no", "46 s", "2.5e-10", "0", "no", "18 h", "45 min"),
    "c": ("1e-4", "4", "no", "35 s", "2.5e-10", "NA", "yes", "NA", "out of memory"),
    "d": ("1e-4", "0", "no", "12 s", "2.5e-10", "0", "no", "52 s", "16 s"),
    "e": ("1e-4", "4", "no", "52 s", "2.5e-10", "2", "no", "35 h", "5 h and 42 min"),
    "f@1e-2": ("1e-2", "0", "yes", "12 min", "1e-2", "2", "yes", "42 s", "42 s"),
    "f@1e-3": ("1e-3", "0", "yes", "90 min", "1e-3", "2", "yes", "41 s", "41 s"),
}

# The learner's copy of one of a lesson's own files: every region
#
#     // BEGIN SOLUTION: W(r, h), eq. (10)
#     ... the reference's lines ...
#     // END SOLUTION
#
# becomes a gap that says, when it runs, that it is not written yet:
#
#     // Your code: W(r, h), eq. (10).
#     SPH_NOT_WRITTEN("lesson 01: W(r, h), eq. (10)");
#
# Everything else is kept as it is, and a banner at the top says whose copy
# it is. The reference is the one source, so the two cannot drift
# (nbgrader's idea).
#
#   awk -v lesson=01 -v source=lessons/01_kernel/kernel.cpp -f tools/skeleton.awk lessons/01_kernel/kernel.cpp
BEGIN {
    if (lesson == "" || source == "") { print "skeleton.awk: give -v lesson=NN -v source=FILE" > "/dev/stderr"; exit 2 }
    name = source; sub(/^.*\//, "", name)
    print "// Your " name " of lesson " lesson ", made by ./learn: each function's body"
    print "// is yours to write, where it says \"Your code\""
    print "// (the SPH_NOT_WRITTEN line below it says, when it runs, that you have not"
    print "// yet: delete it as you start). ./learn checks your functions, ./learn hint"
    print "// gives a hint, ./learn reset " lesson " starts the lesson again (keeping this"
    print "// file as a backup); ./learn solution " lesson " shows the reference once the"
    print "// lesson passes. What your functions are given: worksheet/card.md."
    print ""
    inside = 0
    gaps = 0
}
inside {
    if ($0 ~ /\/\/ END SOLUTION/) inside = 0
    next
}
/^[ \t]*\/\/ BEGIN SOLUTION: / {
    indent = $0
    sub(/\/\/ BEGIN SOLUTION: .*$/, "", indent)
    what = $0
    sub(/^[ \t]*\/\/ BEGIN SOLUTION: /, "", what)
    print indent "// Your code: " what "."
    print indent "SPH_NOT_WRITTEN(\"lesson " lesson ": " what "\");"
    inside = 1
    ++gaps
    next
}
/^[ \t]*\/\/ (BEGIN|END) SOLUTION/ {
    print source ":" NR ": a solution marker out of place: " $0 > "/dev/stderr"
    failed = 1
    exit 2
}
{ print }
END {
    if (failed) exit 2
    if (inside) { print source ": a BEGIN SOLUTION region is not closed" > "/dev/stderr"; exit 2 }
    if (gaps == 0) { print source ": no BEGIN SOLUTION region" > "/dev/stderr"; exit 2 }
}

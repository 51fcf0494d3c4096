# low_damping.sed - examples/sortie.ini made the low-damping body of the
# damping watch's flights (tests/host/watch_detect.sh, tests/vm/test_watch.sh):
# cd 1.0 and 10 kg, its bowing damping 0.030 at 48 m and 50 m/s, 0.015 at
# 38 m, 0.002 at 32 m, zero near 31 m (quasi-static light wire).
#   sed -f tests/host/low_damping.sed examples/sortie.ini
s/^cd *=.*/cd = 1.0/
s/^mass_kg *=.*/mass_kg = 10/

# fitted to the paper's paper3 by tools/fit_paper_tables.py (draw 350, seed 1)
# N = 15, xi = 20, unique optimum at level 6, 41 feasible prefixes, 440 edges
# figures (50 seeds, --steady-episodes 100 --beta 0.001): lrnd 2671.3 438.1 298.2; hlrnd 2451.5 435.2 157.8; heg 1410.7 332.6 146.7
# mean relative error to the paper's 21.0 %, worst 64.7 %
paper: {lrnd: [3496, 665, 181], hlrnd: [2868, 588, 160], heg: [1189, 331, 156]}
target: T
objects: [O1, O2, O3, O4, O5, O6, O7, O8, O9, O10, O11, O12, O13, O14, O15]
access:
  O1: [[]]
  O2: [[O1]]
  O3: [[O2]]
  O4: [[O3]]
  O5: [[O4]]
  O9: [[O12, O14]]
  O11: [[O1]]
  O12: [[O4]]
  T: [[O5]]

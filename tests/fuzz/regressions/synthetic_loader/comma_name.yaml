target: T
objects: ["A,B", A]
access:
  A: [[]]
  T: [[A]]

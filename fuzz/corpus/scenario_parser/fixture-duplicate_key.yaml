vessel:
  K: 0.707
  K: 0.8

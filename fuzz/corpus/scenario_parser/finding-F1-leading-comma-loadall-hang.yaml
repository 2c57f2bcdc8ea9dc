,vessel:
  K: 0.707
path:0initial:.8

vessel:
  T: -1

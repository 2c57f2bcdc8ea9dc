vessel:
  K: fast

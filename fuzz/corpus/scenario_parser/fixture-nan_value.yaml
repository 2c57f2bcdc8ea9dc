vessel:
  T: .nan

# vessel.Tt is a misspelling of vessel.T.
vessel:
  K: 0.707
  Tt: 0.332

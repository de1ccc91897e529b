tracking:
  focus:
    enabled: 1

extends: bad_base.yaml
stop:
  time: 4

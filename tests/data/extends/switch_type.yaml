# Extends base.yaml with another command type: the command mapping is
# replaced, not merged (moves_rev would be unknown to open_loop).
extends: base.yaml
command:
  type: open_loop
  source_voltage: 10

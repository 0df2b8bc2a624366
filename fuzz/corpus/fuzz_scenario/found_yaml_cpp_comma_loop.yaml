,30d: 4}
navigator:
  type.v_max_up<p: 1e999}
// placeholder until the I/O room lands

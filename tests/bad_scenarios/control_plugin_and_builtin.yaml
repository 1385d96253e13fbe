# a plugin and a built-in controller at once
control:
  controller: mptp
  plugin: support/not_a_plugin.so

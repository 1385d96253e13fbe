# the plugin file does not exist
control:
  controller: none
  plugin: no_such_plugin.so

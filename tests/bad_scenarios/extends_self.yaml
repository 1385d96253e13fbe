# a file extending itself
extends: extends_self.yaml

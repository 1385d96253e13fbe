# a second document would be dropped silently
duration_s: 60
---
duration_s: 30

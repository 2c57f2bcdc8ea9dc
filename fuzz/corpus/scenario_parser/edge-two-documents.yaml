name: one
---
name: two
...

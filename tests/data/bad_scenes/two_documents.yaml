scene: zero_gravity_droplet
---
scene: zero_gravity_droplet

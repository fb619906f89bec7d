# RSS parameters for `pgame study --envelope`: those of intersection_envelope.yaml, and a
# crosser is assumed to stop gaining speed 0.5 s (the response time) after any instant
# (`others_accel_time`), RSS's reasonable other that need not brake: a driver who never
# reacts and holds its speed stays covered, one who keeps accelerating towards the crossing
# does not. docs/safety-envelope.md describes both.
margin: 0.25
others_accel_time: 0.5

rslam_suite: 1
name: with_failure
pipelines:
  - { name: good, config: good.yaml }
  - { name: broken, config: throws.yaml }
sequences:
  - { name: only, set: [] }

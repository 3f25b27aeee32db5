rslam: 1
pipeline: nothing
nodes: []

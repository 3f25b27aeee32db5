# train.alignment: the paper's self-supervised alignment classifier training (and its held-out
# evaluation) as a sink node, so `rslam train alignment` is an ordinary pipeline run.
rslam_add_plugin(train_alignment SOURCES src/plugin.cpp LINK rslam_quality rslam_io)

# The annotation session library and its OpenCV window land here.

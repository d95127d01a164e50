// The public entry point of the GAN-CNMP core: include this one header to use the library.
//
//   geometry.hpp    strokes, polylines, arc-length resampling, input limits and checks
//   canonical.hpp   the model's frame: closed loop, bounding box, clockwise, start at the top
//   vocabulary.hpp  the shapes a model knows, as data (stored in its model file)
//   pose.hpp        the turn that fits a stroke best to each shape
//   shapes.hpp      human-like drawings of any shape of a vocabulary
//   layers.hpp      dense layer, activations (ReLU, tanh, softplus), MLP: forward and backward
//   cnmp.hpp        the conditional generator (encoder, mean, decoder)
//   discriminator.hpp, losses.hpp, adam.hpp   the rest of GAN-CNMP training
//   training.hpp    data pool, batches, one training step, checkpoint state
//   model.hpp, model_file.hpp   a trained model and its JSON file
//   shape_ops.hpp   auto-correct, auto-complete, latent
//   grouping.hpp    shapes drawn in several strokes
//   classify.hpp    model-free measures (nearest ideal shape, shape error)
//   smoothness.hpp  how clean an outline looks: turning, sharpest turn, straight sides
//   clean_outline.hpp  the network's trajectory cleaned: straight sides, sharp corners, smooth curves
//   stroke_json.hpp the JSON Lines stroke format of the tools
//   teach.hpp       a shape of one's own taught from a few drawings; forgetting it
#pragma once

#include "canonical.hpp"
#include "classify.hpp"
#include "clean_outline.hpp"
#include "errors.hpp"
#include "geometry.hpp"
#include "grouping.hpp"
#include "model.hpp"
#include "model_file.hpp"
#include "open_fit.hpp"
#include "pose.hpp"
#include "shape_ops.hpp"
#include "shapes.hpp"
#include "smoothness.hpp"
#include "stroke_json.hpp"
#include "teach.hpp"
#include "training.hpp"
#include "vocabulary.hpp"

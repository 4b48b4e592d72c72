#pragma once
// The parts of LibTorch that lwrl uses (tensors, autograd, nn::Module, Linear and Conv layers,
// gradient clipping, the Adam, SGD and LBFGS optimisers, archives, TorchScript), included instead
// of <torch/torch.h>, which adds every nn module and functional, data loaders and more: with
// gcc 12 every torch translation unit then spends ~5 s less instantiating the templates those
// headers use (measured: 11.4 s -> 6.0 s for an empty unit). Also the precompiled torch header
// (core/torch/CMakeLists.txt). A file that needs another part of torch includes it itself.
#include <torch/autograd.h>
#include <torch/nn/module.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/utils/clip_grad.h>
#include <torch/optim/adam.h>
#include <torch/optim/lbfgs.h>
#include <torch/optim/sgd.h>
#include <torch/script.h>
#include <torch/serialize.h>
#include <torch/types.h>

// Everything a plugin author includes.
#pragma once
#include "rslam/conditioning.hpp"
#include "rslam/keyframes.hpp"
#include "rslam/message.hpp"
#include "rslam/params.hpp"
#include "rslam/plugin.hpp"
#include "rslam/roles.hpp"
#include "rslam/types.hpp"
#include "rslam/version.hpp"

#pragma once
// Included last by the FCL probes: FCL's every header includes fcl/config.h,
// so its guard tells whether anything included before reached FCL.
#if defined(FCL_CONFIG_H_)
#error "a public header includes FCL: FCL belongs in core/collision's .cpp files and detail/"
#endif

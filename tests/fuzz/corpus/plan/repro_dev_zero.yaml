model: {urdf: /dev/zero}
phases: [{name: a, controller: hold, duration: 1}]

table:
  height: .nan
robot: {camera: {width: 99999}}
clutter: {count: 51}

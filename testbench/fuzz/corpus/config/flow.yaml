{ft: {levels: 2, window: 15}, be: {horizon: 20}}

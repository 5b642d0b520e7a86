# simulator app lands here

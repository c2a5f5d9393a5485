out.blob = testpack::Blob{param.text, frame.current};
